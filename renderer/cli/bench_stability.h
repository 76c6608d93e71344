// `nsc bench --stability`: the stability suite (tests/stability/), one scene per failure mode of
// method.md §4, each method's failure rate against the reference. Written by the stability suite;
// `nsc bench` hands it every word after `bench` when --stability is among them.
#pragma once

#include <string>
#include <vector>

namespace nsc::cli {

int RunBenchStability(const std::vector<std::string>& args);

}  // namespace nsc::cli
