#pragma once
// Transitional: the network files are sim/io/graphml.h, sim/io/network_json.h and
// sim/io/network_files.h (load_network, by content). Kept for the callers outside sim/io,
// replay and the CLI's own commands (cli/sweep_command.cpp, tests/sim/sweep, bench/) until
// they include what they use.

#include "sim/io/graphml.h"
#include "sim/io/network_files.h"
#include "sim/io/network_json.h"
