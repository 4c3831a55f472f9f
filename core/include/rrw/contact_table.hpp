// WHRAILA1 wheel/rail contact tables (thesis Appendix C, the file NLINMOD reads as 'LKUP'): the
// parsed table in its own full-size units (the model-scale geometry built from it is in
// contact_table_geometry.hpp).
//
// File format: '#' starts a comment line; blank lines are skipped; every other line is one row of
// nine whitespace-separated numbers  I XW RR YR RL YL MR ML WR  (row number; lateral displacement,
// right and left rolling radii, right and left rail heights, all in inches, full size; right and
// left contact angles and the wheelset roll angle, rad). Any range and any uniform step, at least
// 3 rows. resources/contact/whraila1_aar_wide_flange_132re.txt is the thesis's table.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace rrw {

struct ContactTableRow {
  double xw = 0;  // lateral displacement, in (positive: towards the left flange)
  double rr = 0, yr = 0;  // right wheel rolling radius, right rail height, in
  double rl = 0, yl = 0;  // left wheel rolling radius, left rail height, in
  double mr = 0, ml = 0;  // right and left contact angles, rad
  double wr = 0;  // wheelset roll angle, rad
  int line = 0;  // line of the source file the row came from
};

struct ContactTable {
  std::string source;  // the file name (or the name given to parseContactTable)
  std::vector<ContactTableRow> rows;
  double step() const;  // uniform XW step, in: (last - first) / (rows - 1)
};

// Parses and validates a table. Throws InputError naming `source` and the line: a row without
// exactly 9 fields, a field that is not a number, a non-finite number, a row number that is not
// a whole number, a rolling radius <= 0, a contact angle outside (-pi/2, pi/2), XW not strictly
// increasing, a step differing from the first by more than 1% (a gap or uneven spacing), or fewer
// than 3 rows (reported at the last line; an empty file at line 1).
ContactTable parseContactTable(std::string_view text, std::string source);
// Reads and parses a file; InputError naming the file when it cannot be read.
ContactTable readContactTable(const std::filesystem::path& path);
// The thesis's table, from the resource directory (see resources.hpp).
ContactTable bundledContactTable();
inline constexpr std::string_view kBundledContactTable =
    "contact/whraila1_aar_wide_flange_132re.txt";

}  // namespace rrw
