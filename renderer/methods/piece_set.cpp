#include "renderer/methods/piece_set.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace nsc::render {
namespace {

// Breaks of the full decomposition cut to [lo, hi].
std::vector<double> CutBreaks(const std::vector<double>& all, double lo, double hi) {
    std::vector<double> out{lo};
    for (double b : all)
        if (b > lo && b < hi) out.push_back(b);
    out.push_back(hi);
    return out;
}

// Each interval of `breaks` cut into `split` equal parts.
std::vector<double> Refine(const std::vector<double>& breaks, int split) {
    if (split <= 1 || breaks.size() < 2) return breaks;
    std::vector<double> out;
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i)
        for (int k = 0; k < split; ++k)
            out.push_back(k == 0 ? breaks[i] : breaks[i] + (breaks[i + 1] - breaks[i]) * k / split);
    out.push_back(breaks.back());
    return out;
}

}  // namespace

PieceSet::PieceSet(const nurbs::Surface& surface, int split) : surface_(&surface) {
    const glm::dvec2 ur = surface.URange(), vr = surface.VRange();
    if (!(ur.y > ur.x) || !(vr.y > vr.x)) return;  // empty range: nothing to hit
    breaksU_ = Refine(CutBreaks(surface.BreaksU(), ur.x, ur.y), split);
    breaksV_ = Refine(CutBreaks(surface.BreaksV(), vr.x, vr.y), split);
    const int nu = PiecesU(), nv = PiecesV();
    pieces_.resize(std::size_t(nu) * nv);
    std::vector<char> filled(pieces_.size(), 0);
    for (nurbs::BezierPatch& b : surface.DecomposeBezier()) {
        const double ua = std::max(b.u0, ur.x), ub = std::min(b.u1, ur.y);
        const double va = std::max(b.v0, vr.x), vb = std::min(b.v1, vr.y);
        if (!(ub > ua) || !(vb > va)) continue;
        const int iu0 =
            int(std::lower_bound(breaksU_.begin(), breaksU_.end(), ua) - breaksU_.begin());
        const int iv0 =
            int(std::lower_bound(breaksV_.begin(), breaksV_.end(), va) - breaksV_.begin());
        // The grid cells inside this piece: one, or split x split of them.
        for (int iv = iv0; iv < nv && breaksV_[iv] < vb; ++iv)
            for (int iu = iu0; iu < nu && breaksU_[iu] < ub; ++iu) {
                const int k = iu + iv * nu;
                const double ca = breaksU_[iu], cb = breaksU_[iu + 1], cc = breaksV_[iv],
                             cd = breaksV_[iv + 1];
                if (ca > b.u0 || cb < b.u1 || cc > b.v0 || cd < b.v1)
                    pieces_[k] = nurbs::SubPatch(b, ca, cb, cc, cd);
                else
                    pieces_[k] = b;
                pieces_[k].u0 = ca, pieces_[k].u1 = cb, pieces_[k].v0 = cc, pieces_[k].v1 = cd;
                filled[k] = 1;
            }
    }
    for (std::size_t k = 0; k < pieces_.size(); ++k)
        if (!filled[k]) {  // not expected; keep the grid consistent with an empty piece
            pieces_.clear();
            minWeight_.clear();
            breaksU_.clear();
            breaksV_.clear();
            return;
        }
    minWeight_.resize(pieces_.size());
    for (std::size_t k = 0; k < pieces_.size(); ++k) {
        double w = HUGE_VAL;
        for (const auto& p : pieces_[k].points) w = std::min(w, p.w);
        minWeight_[k] = w;
    }
    std::vector<glm::dvec3> centres(pieces_.size());
    order_.resize(pieces_.size());
    std::iota(order_.begin(), order_.end(), 0);
    for (std::size_t k = 0; k < pieces_.size(); ++k) {
        nurbs::Bounds3 b = pieces_[k].HullBounds();
        centres[k] = b.Center();
        bounds_.Extend(b);
    }
    diagonal_ = glm::length(bounds_.Diagonal());
    // Closed directions: clamped knots put the boundary curves on the first and last control
    // rows, so equal rows mean the surface meets itself there.
    const double eps = 1e-12 * (1 + diagonal_);
    auto clampedEnds = [](const std::vector<double>& k, int order) {
        const int m = int(k.size());
        for (int i = 1; i < order; ++i)
            if (k[i] != k[0] || k[m - 1 - i] != k[m - 1]) return false;
        return true;
    };
    auto same = [&](const glm::dvec4& a, const glm::dvec4& b) {
        return std::abs(a.w - b.w) <= 1e-12 * std::abs(a.w) &&
               glm::length(glm::dvec3(a) / a.w - glm::dvec3(b) / b.w) <= eps;
    };
    const glm::dvec2 ud = surface.UDomain(), vd = surface.VDomain();
    if (ur == ud && clampedEnds(surface.KnotsU(), surface.OrderU())) {
        closedU_ = true;
        for (int j = 0; j < surface.CountV() && closedU_; ++j)
            closedU_ =
                same(surface.ControlPointW(0, j), surface.ControlPointW(surface.CountU() - 1, j));
    }
    if (vr == vd && clampedEnds(surface.KnotsV(), surface.OrderV())) {
        closedV_ = true;
        for (int i = 0; i < surface.CountU() && closedV_; ++i)
            closedV_ =
                same(surface.ControlPointW(i, 0), surface.ControlPointW(i, surface.CountV() - 1));
    }
    nodes_.reserve(2 * pieces_.size());
    BuildNode(0, int(pieces_.size()), centres);
}

int PieceSet::BuildNode(int first, int count, std::vector<glm::dvec3>& centres) {
    const int index = int(nodes_.size());
    nodes_.emplace_back();
    nurbs::Bounds3 box, cb;
    for (int k = first; k < first + count; ++k) {
        box.Extend(pieces_[order_[k]].HullBounds());
        cb.Extend(centres[order_[k]]);
    }
    // A box with zero thickness still has to be hit: pad by a relative epsilon.
    const glm::dvec3 pad =
        1e-9 * (glm::dvec3(glm::length(box.Diagonal())) + glm::abs(box.lo) + glm::abs(box.hi));
    box.lo -= pad;
    box.hi += pad;
    nodes_[index].box = box;
    if (count <= 2) {
        nodes_[index].first = first;
        nodes_[index].count = count;
        return index;
    }
    const glm::dvec3 ext = cb.Diagonal();
    const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
    const int mid = first + count / 2;
    std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count,
                     [&](int a, int b) { return centres[a][axis] < centres[b][axis]; });
    BuildNode(first, mid - first, centres);
    const int right = BuildNode(mid, first + count - mid, centres);
    nodes_[index].right = right;
    return index;
}

int PieceSet::FindPiece(double u, double v) const {
    if (pieces_.empty()) return -1;
    if (!(u >= breaksU_.front() && u <= breaksU_.back() && v >= breaksV_.front() &&
          v <= breaksV_.back()))
        return -1;
    auto find = [](const std::vector<double>& b, double x) {
        if (b.size() == 2) return 0;  // one span (most patches): x is in range, checked above
        int i = int(std::upper_bound(b.begin(), b.end(), x) - b.begin()) - 1;
        return std::clamp(i, 0, int(b.size()) - 2);
    };
    return find(breaksU_, u) + find(breaksV_, v) * PiecesU();
}

}  // namespace nsc::render
