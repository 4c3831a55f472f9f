#include "rrw/about.hpp"

namespace rrw {

std::string versionText(std::string_view program, std::string_view version) {
  std::string text(program);
  text += ' ';
  text += version;
  text +=
      "\nCopyright (C) 2026 Roller Rig Workbench developers\n"
      "License GPL-3.0-or-later: GNU GPL version 3 or later <https://gnu.org/licenses/gpl.html>.\n"
      "This is free software: you are free to change and redistribute it.\n"
      "There is NO WARRANTY, to the extent permitted by law.\n";
  return text;
}

}  // namespace rrw
