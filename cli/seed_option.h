#pragma once
// A check for --seed options: CLI11 alone turns "-1" into 18446744073709551615 and
// saturates 2^64 silently; a seed must be written as what it is, 0 to 2^64 - 1.

#include <CLI/CLI.hpp>

namespace loopscope {

// "--seed: -1 is not a seed (an integer from 0 to 18446744073709551615)"
CLI::Validator seed_validator();

}  // namespace loopscope
