#pragma once
// The loopscope command line as both halves of the program set it up: the binary (every
// command that draws nothing) and the drawing module (cli/render_module.h). Both parse the
// whole argv with the same description, version flag and exit codes, so a drawing command
// reads and fails exactly as if it were built into the binary.
//
// An unknown word is named at every level of subcommands, with the valid ones and the
// nearest of them: "loopscope replay: unknown subcommand 'lops' (one of: info, state,
// events, loops, verify, clip); did you mean 'loops'?", "loopscope run: unknown option
// '--vehicle'; did you mean '--vehicles'?".

#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

namespace loopscope {

void describe_loopscope_app(CLI::App* app);

// Parses argv into `app`: -1 when a command is to run; otherwise the exit status after
// help or the version (0) or a usage message (2).
int parse_loopscope_args(CLI::App& app, int argc, char** argv);

// The usage message for the first word of argv that `app` does not know (a subcommand or an
// option), or "" when every word is known. Exposed for tests.
std::string unknown_word_message(CLI::App& app, int argc, char** argv);

// A check that a number lies in lo..hi, as CLI::Range does, but naming the bounds as the
// shortest text that reads back as them ("1 to 100", not "1.000000 to 100.000000").
CLI::Validator number_range(double lo, double hi);

// The candidate nearest to `word` (by edit distance, transpositions counting one) if it is
// near enough to be a likely typo, else "".
std::string nearest_word(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace loopscope
