#include "cli/command_line.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include "sim/base/number_text.h"

namespace loopscope {

namespace {

// Optimal string alignment distance: insertions, deletions, substitutions and swaps of two
// neighbours ("lopos" -> "loops") each cost one.
size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

std::string command_path(const CLI::App* app) {
  std::string path;
  for (const CLI::App* a = app; a && a->get_parent(); a = a->get_parent()) {
    path = " " + a->get_name() + path;
  }
  return "loopscope" + path;
}

std::vector<std::string> subcommand_names(CLI::App* app) {
  std::vector<std::string> names;
  for (CLI::App* sub : app->get_subcommands({})) names.push_back(sub->get_name());
  return names;
}

bool has_positionals(CLI::App* app) {
  for (const CLI::Option* o : app->get_options()) {
    if (o->get_positional()) return true;
  }
  return false;
}

// The option of `app` (or of a parent: CLI11 takes those too) that `flag` names, if any.
const CLI::Option* find_option(CLI::App* app, const std::string& flag) {
  for (CLI::App* a = app; a; a = a->get_parent()) {
    for (const CLI::Option* o : a->get_options()) {
      if (o->get_positional()) continue;
      if (o->check_name(flag)) return o;
    }
  }
  return nullptr;
}

std::vector<std::string> option_names(CLI::App* app) {
  std::vector<std::string> names;
  for (const CLI::Option* o : app->get_options()) {
    for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
    for (const std::string& n : o->get_snames()) names.push_back("-" + n);
  }
  names.push_back("--help");
  return names;
}

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string near = nearest_word(word, candidates);
  return near.empty() ? "" : "; did you mean '" + near + "'?";
}

}  // namespace

std::string nearest_word(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_distance = std::string::npos;
  for (const std::string& c : candidates) {
    const size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  // A typo, or a word cut short ("box" for "boxplot"): not any word at all.
  const size_t bare = word.find_first_not_of('-');
  const size_t letters = bare == std::string_view::npos ? 0 : word.size() - bare;
  const bool prefix = !best.empty() && letters >= 2 && best.rfind(word, 0) == 0;
  if (best.empty() || (best_distance > std::max<size_t>(1, letters / 3) && !prefix)) {
    for (const std::string& c : candidates) {
      if (letters >= 2 && c.rfind(word, 0) == 0) return c;
    }
    return "";
  }
  return best;
}

std::string unknown_word_message(CLI::App& app, int argc, char** argv) {
  CLI::App* current = &app;
  bool values_follow = false;  // after an option that takes a list: words are its values
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--") break;
    if (word.size() > 1 && word[0] == '-' && !(word[1] >= '0' && word[1] <= '9') &&
        word[1] != '.') {
      values_follow = false;
      const std::string flag = word.substr(0, word.find('='));
      const CLI::Option* o = find_option(current, flag);
      if (!o) {
        return command_path(current) + ": unknown option '" + flag + "'" +
               did_you_mean(flag, option_names(current)) + " (see " + command_path(current) +
               " --help)";
      }
      if (o->get_expected_max() > 1) values_follow = true;
      if (o->get_type_size() > 0 && word.find('=') == std::string::npos &&
          o->get_expected_max() == 1) {
        ++i;  // its value
      }
      continue;
    }
    if (values_follow) continue;
    const std::vector<std::string> subs = subcommand_names(current);
    if (subs.empty()) continue;  // a positional argument of a leaf command
    auto it = std::find_if(subs.begin(), subs.end(), [&](const std::string& s) {
      return current->get_subcommand(s)->check_name(word);
    });
    if (it != subs.end()) {
      current = current->get_subcommand(*it);
      continue;
    }
    if (has_positionals(current)) continue;
    return command_path(current) + ": unknown subcommand '" + word + "' (one of: " + join(subs) +
           ")" + did_you_mean(word, subs) + " (see " + command_path(current) + " --help)";
  }
  return "";
}

// A bound as a person types it: whole numbers in full ("100000", not "1e+05").
static std::string bound_text(double v) {
  if (std::abs(v) < 1e15 && v == std::floor(v)) return std::to_string(static_cast<long long>(v));
  return shortest_number(v);
}

CLI::Validator number_range(double lo, double hi) {
  const std::string bounds = bound_text(lo) + " to " + bound_text(hi);
  return CLI::Validator(
      [lo, hi, bounds](std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value)) return "'" + text + "' is not a number";
        if (!(value >= lo && value <= hi)) return text + " is out of range (" + bounds + ")";
        return "";
      },
      "in " + bounds, "NUMBER_RANGE");
}

void describe_loopscope_app(CLI::App* app) {
  app->description("loopscope: routing loops in multi-agent vehicle rerouting");
  app->set_version_flag("--version", std::string("loopscope ") + LOOPSCOPE_VERSION);
  app->require_subcommand(1);
}

int parse_loopscope_args(CLI::App& app, int argc, char** argv) {
  if (const std::string message = unknown_word_message(app, argc, argv); !message.empty()) {
    std::cerr << message << "\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Named as every other failure is: by the command that was being parsed.
    const CLI::App* command = &app;
    for (auto subs = app.get_subcommands(); !subs.empty(); subs = subs.front()->get_subcommands()) {
      command = subs.front();
    }
    std::cerr << command_path(command) << ": " << e.what() << " (see " << command_path(command)
              << " --help)\n";
    return 2;  // every usage error exits 2
  }
  return -1;
}

}  // namespace loopscope
