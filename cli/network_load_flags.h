#pragma once
// The flags that say how to read a network file where the file does not: the units of a TNTP
// set (sim/io/network_load_options.h). Shared by run, render loop and network info/import.

#include <string>

#include <CLI/CLI.hpp>

#include "sim/base/status.h"
#include "sim/io/network_load_options.h"

namespace loopscope {

struct NetworkLoadFlags {
  std::string tntp_time_unit = "min";
  std::string tntp_length_unit = "m";
  std::string tntp_coordinate_unit = "m";
};

// Registers --tntp-time-unit, --tntp-length-unit and --tntp-coordinate-unit on `cmd`.
void add_network_load_flags(CLI::App* cmd, NetworkLoadFlags* flags);

// The load options the flags give; InvalidArgument names the flag.
Status network_load_options(const NetworkLoadFlags& flags, NetworkLoadOptions* out);

}  // namespace loopscope
