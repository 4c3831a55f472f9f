#include "cli_reference.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <string_view>
#include <vector>

namespace rrw::cli {
namespace {

using Options = std::vector<const CLI::Option*>;

std::vector<const CLI::App*> subcommands(const CLI::App& app) {
  return app.get_subcommands([](const CLI::App* s) { return !s->get_group().empty(); });
}

bool isHelp(const CLI::Option* o) {
  const auto& l = o->get_lnames();
  return std::find(l.begin(), l.end(), "help") != l.end() ||
         std::find(l.begin(), l.end(), "help-all") != l.end();
}

// The options a user sees in `sub --help`, in the order they were added (help left out).
Options visibleOptions(const CLI::App& sub) {
  Options out;
  for (const CLI::Option* o : sub.get_options())
    if (!o->get_group().empty() && !isHelp(o)) out.push_back(o);
  return out;
}

std::string primaryName(const CLI::Option* o) {
  if (o->get_positional() && !o->nonpositional()) return o->get_name(true, false);
  if (!o->get_lnames().empty()) return "--" + o->get_lnames().front();
  return "-" + o->get_snames().front();
}

bool isFlag(const CLI::Option* o) { return o->get_expected_max() == 0; }

// The fixed set of values of an option checked by CLI::IsMember ("TEXT:{a,b}"), else empty.
std::vector<std::string> choices(const CLI::Option* o) {
  const std::string t = o->get_type_name();
  const auto open = t.find('{'), close = t.find('}');
  std::vector<std::string> out;
  if (open == std::string::npos || close == std::string::npos || close < open) return out;
  std::stringstream items(t.substr(open + 1, close - open - 1));
  for (std::string item; std::getline(items, item, ',');) out.push_back(item);
  return out;
}

bool wantsFile(const CLI::Option* o) {
  const std::string t = o->get_type_name();
  return t.find("FILE") != std::string::npos || t.find("PATH") != std::string::npos;
}

// What the value looks like: the choices, FILE, or CLI11's type (FLOAT, INT, TEXT).
std::string metavar(const CLI::Option* o) {
  const auto c = choices(o);
  if (!c.empty()) {
    std::string s;
    for (const auto& v : c) s += (s.empty() ? "" : "|") + v;
    return s;
  }
  if (wantsFile(o)) return "FILE";
  std::string t = o->get_type_name();
  t = t.substr(0, t.find(':'));
  return t.empty() ? "VALUE" : t;
}

std::string roff(std::string_view s) {
  std::string out;
  bool lineStart = true;
  for (char c : s) {
    if (lineStart && (c == '.' || c == '\'')) out += "\\&";
    if (c == '\\')
      out += "\\e";
    else if (c == '-')
      out += "\\-";
    else
      out += c;
    lineStart = c == '\n';
  }
  return out;
}

std::string sentence(std::string s) {
  if (!s.empty() && s.back() != '.') s += '.';
  return s;
}

void optionEntry(std::ostream& out, const CLI::Option* o, const std::string& note = "") {
  out << ".TP\n";
  if (o->get_positional() && !o->nonpositional()) {
    out << ".I " << roff(primaryName(o)) << "\n";
  } else {
    std::string names;
    for (const auto& s : o->get_snames()) names += (names.empty() ? "" : ", ") + ("-" + s);
    for (const auto& l : o->get_lnames()) names += (names.empty() ? "" : ", ") + ("--" + l);
    if (isFlag(o))
      out << ".B " << roff(names) << "\n";
    else
      out << ".BI " << roff(names) << " \" " << roff(metavar(o)) << "\"\n";
  }
  std::string text = sentence(o->get_description());
  if (!o->get_default_str().empty() && !isFlag(o))
    text += " Default: " + o->get_default_str() + ".";
  if (o->get_required()) text += " Required.";
  if (o->get_expected_max() == CLI::detail::expected_max_vector_size && !isFlag(o) &&
      o->get_description().find("repeatable") == std::string::npos)
    text += " Repeatable.";
  if (!note.empty()) text += " " + note;
  out << roff(text) << "\n";
}

std::string list(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i)
    s += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return s;
}

void sharedSection(std::ostream& out, const CLI::App& app, const char* group, const char* title) {
  // Every option of the group, first definition first, with the subcommands taking each.
  std::vector<std::string> takers;
  std::vector<const CLI::Option*> options;
  std::map<std::string, std::vector<std::string>> by;
  for (const CLI::App* sub : subcommands(app)) {
    bool takes = false;
    for (const CLI::Option* o : visibleOptions(*sub)) {
      if (o->get_group() != group) continue;
      takes = true;
      const std::string name = primaryName(o);
      if (by[name].empty()) options.push_back(o);
      by[name].push_back(sub->get_name());
    }
    if (takes) takers.push_back(sub->get_name());
  }
  if (options.empty()) return;
  out << ".SH " << title << "\n" << roff("Taken by " + list(takers) + ".") << "\n";
  for (const CLI::Option* o : options) {
    const auto& who = by[primaryName(o)];
    optionEntry(out, o, who.size() == takers.size() ? "" : "Only " + list(who) + ".");
  }
}

bool isShared(const CLI::Option* o) {
  const std::string& g = o->get_group();
  return g == kCommonGroup || g == kNonlinearGroup || g == kRecordingGroup;
}

}  // namespace

std::string manPageSections(const CLI::App& app) {
  std::ostringstream out;
  sharedSection(out, app, kCommonGroup, "COMMON OPTIONS");
  sharedSection(out, app, kNonlinearGroup, "NONLINEAR MODEL OPTIONS");
  sharedSection(out, app, kRecordingGroup, "RECORDING OPTIONS");
  out << ".SH SUBCOMMANDS\n";
  for (const CLI::App* sub : subcommands(app)) {
    out << ".SS " << sub->get_name() << "\n" << roff(sentence(sub->get_description())) << "\n";
    std::vector<std::string> groups;
    for (const CLI::Option* o : visibleOptions(*sub)) {
      if (isShared(o)) {
        const std::string section = o->get_group() == kCommonGroup      ? "COMMON OPTIONS"
                                    : o->get_group() == kNonlinearGroup ? "NONLINEAR MODEL OPTIONS"
                                                                        : "RECORDING OPTIONS";
        if (std::find(groups.begin(), groups.end(), section) == groups.end())
          groups.push_back(section);
        continue;
      }
      optionEntry(out, o);
    }
    std::string footer = sub->get_footer();
    while (!footer.empty() && footer.back() == '\n') footer.pop_back();
    while (!footer.empty() && footer.front() == '\n') footer.erase(0, 1);
    if (!footer.empty()) {
      std::size_t start = 0;
      while (start < footer.size()) {
        const std::size_t end = footer.find("\n\n", start);
        const std::string para = footer.substr(start, end == std::string::npos ? end : end - start);
        out << ".PP\n" << roff(para) << "\n";
        if (end == std::string::npos) break;
        start = end + 2;
      }
    }
    if (!groups.empty()) {
      std::vector<std::string> quoted;
      for (const auto& g : groups) quoted.push_back("\\fB" + g + "\\fR");
      out << ".PP\nAlso the " << list(quoted) << ".\n";
    }
  }
  return out.str();
}

std::string bashCompletion(const CLI::App& app) {
  std::ostringstream out;
  const auto subs = subcommands(app);
  std::string names;
  for (const CLI::App* s : subs) names += (names.empty() ? "" : " ") + s->get_name();
  out << "# bash completion for rollerrig-cli; generated by `rollerrig-cli "
         "--generate-bash-completion` from the CLI's own option definitions.\n"
         "_rollerrig_cli() {\n"
         "  local cur=\"${COMP_WORDS[COMP_CWORD]}\" prev=\"${COMP_WORDS[COMP_CWORD-1]}\"\n"
         "  local sub=\"\" i\n"
         "  for ((i = 1; i < COMP_CWORD; i++)); do\n"
         "    case \"${COMP_WORDS[i]}\" in\n"
         "      "
      <<
      [&] {
        std::string alts;
        for (const CLI::App* s : subs) alts += (alts.empty() ? "" : "|") + s->get_name();
        return alts;
      }()
      << ") sub=\"${COMP_WORDS[i]}\"; break ;;\n"
         "    esac\n"
         "  done\n"
         "  if [[ -z $sub ]]; then\n"
         "    COMPREPLY=($(compgen -W \""
      << names
      << " --help --version\" -- \"$cur\"))\n"
         "    return\n"
         "  fi\n"
         "  local opts=\"\"\n"
         "  case \"$sub\" in\n";
  for (const CLI::App* s : subs) {
    std::string opts = "--help";
    for (const CLI::Option* o : visibleOptions(*s))
      for (const auto& l : o->get_lnames()) opts += " --" + l;
    out << "    " << s->get_name() << ") opts=\"" << opts << "\"\n";
    out << "      case \"$prev\" in\n";
    for (const CLI::Option* o : visibleOptions(*s)) {
      if (isFlag(o) || o->get_lnames().empty()) continue;
      std::string pattern;
      for (const auto& l : o->get_lnames()) pattern += (pattern.empty() ? "--" : "|--") + l;
      const auto c = choices(o);
      if (!c.empty()) {
        std::string words;
        for (const auto& v : c) words += (words.empty() ? "" : " ") + v;
        out << "        " << pattern << ") COMPREPLY=($(compgen -W \"" << words
            << "\" -- \"$cur\")); return ;;\n";
      } else if (wantsFile(o)) {
        out << "        " << pattern << ") COMPREPLY=($(compgen -f -- \"$cur\")); return ;;\n";
      } else {
        out << "        " << pattern << ") return ;;\n";
      }
    }
    out << "      esac ;;\n";
  }
  out << "  esac\n"
         "  if [[ $cur == -* ]]; then\n"
         "    COMPREPLY=($(compgen -W \"$opts\" -- \"$cur\"))\n"
         "  else\n"
         "    COMPREPLY=($(compgen -f -- \"$cur\"))\n"
         "  fi\n"
         "}\n"
         "complete -o filenames -F _rollerrig_cli rollerrig-cli\n";
  return out.str();
}

}  // namespace rrw::cli
