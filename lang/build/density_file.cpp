// density_file df3 "FILE": POV-Ray's voxel file, read while the scene is read (as POV-Ray's
// parser reads it), found and restricted as every file a scene reads is (lang/io/file_access.h).
//
// The format: three big-endian 16-bit sizes x, y, z, then x·y·z voxels, x fastest, of 1, 2 or
// 4 big-endian bytes each; the file's length says which (POV-Ray's Read_Density_File). A file
// of another length, a size of 0 or a file larger than the memory budget allows is this
// pattern's error at the file name.
#include <cstdint>
#include <memory>
#include <string>

#include "lang/build/builders.h"

namespace nsc::lang {

std::shared_ptr<const scene::DensityFile> ReadDensityFile(Evaluator& ev, BlockReader& r) {
    const SourceLoc typeAt = r.HereLoc();
    if (!r.AcceptKeyword("df3"))
        ev.Fail(typeAt, "density_file: expected 'df3' and the file name (POV-Ray's only type)");
    const SourceLoc nameAt = r.HereLoc();
    const Value& nameValue = r.NextValue("the density file name");
    if (nameValue.kind != ValueKind::String)
        ev.Fail(nameAt, "density_file: expected the file name, a string, got " +
                            std::string(KindName(nameValue.kind)));
    const std::string name = nameValue.Str();
    const FileRead read = ev.Files().Find(name, ev.FolderOf(nameAt.file), ev.MaxFileBytes());
    if (read.status != FileRead::Status::Ok)
        ev.Fail(nameAt, "density_file: " + FileReadMessage(read, "density file", name, ev.Files()));
    const std::string& bytes = read.text;
    auto byteAt = [&](std::size_t i) {
        return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i]));
    };
    if (bytes.size() < 6)
        ev.Fail(nameAt, "density_file: '" + name + "' is " + std::to_string(bytes.size()) +
                            " bytes long, shorter than the df3 header's three sizes (6 bytes)");
    auto density = std::make_shared<scene::DensityFile>();
    density->sizeX = static_cast<int>(byteAt(0) << 8 | byteAt(1));
    density->sizeY = static_cast<int>(byteAt(2) << 8 | byteAt(3));
    density->sizeZ = static_cast<int>(byteAt(4) << 8 | byteAt(5));
    const std::uint64_t count = static_cast<std::uint64_t>(density->sizeX) *
                                static_cast<std::uint64_t>(density->sizeY) *
                                static_cast<std::uint64_t>(density->sizeZ);
    const std::uint64_t data = bytes.size() - 6;
    const std::string sizes = std::to_string(density->sizeX) + " x " +
                              std::to_string(density->sizeY) + " x " +
                              std::to_string(density->sizeZ);
    if (count == 0)
        ev.Fail(nameAt, "density_file: '" + name + "' has no voxels (its sizes are " + sizes + ")");
    if (data == count * 4)
        density->bytes = 4;
    else if (data == count * 2)
        density->bytes = 2;
    else if (data == count)
        density->bytes = 1;
    else
        ev.Fail(nameAt, "density_file: '" + name + "' has " + std::to_string(data) +
                            " bytes of voxels, but its sizes " + sizes + " need " +
                            std::to_string(count) + ", " + std::to_string(count * 2) + " or " +
                            std::to_string(count * 4) +
                            " (POV-Ray: \"Invalid density file size\")");
    ev.CheckMemory(nameAt, "the " + sizes + " voxels of density file '" + name + "'",
                   static_cast<std::size_t>(count * sizeof(std::uint32_t)));
    density->voxels.resize(static_cast<std::size_t>(count));
    std::size_t at = 6;
    for (std::uint32_t& v : density->voxels) {
        std::uint32_t value = 0;
        for (int b = 0; b < density->bytes; ++b) value = value << 8 | byteAt(at++);
        v = value;
    }
    return density;
}

}  // namespace nsc::lang
