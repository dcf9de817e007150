// The paper's results regenerated (Homem de Mello and Sanderson, "AND/OR
// graph representation of assembly plans", 1990): `asmplan reproduce`
// writes a report, index.md and its images, computed from the code each
// time: Table I for the synthetic families, Figs. 2 and 4-14 and Tables
// II-IV for the simple product of concepts §7, Table V for it and for the
// real assemblies of a data folder, and animations of the best plan and of
// the recovery. Every item names the command that gives it on its own.
#pragma once

#include <ostream>
#include <string>

namespace asmplan::app {

struct PaperReportOptions {
  std::string simpleProduct = "assets/products/simple";  // as the commands in the report show it
  std::string data;  // a folder of assemblies (one per subfolder) for Table V; empty: none
  // Without `data`: why the real assemblies are left out, as the report says it.
  std::string dataLeftOut = "no folder of assemblies was given (--data none)";
  int familyParts = 15;  // Table I: N = 1..familyParts
};

// Writes the report into `dir` (an existing, empty folder), saying what it
// does on `log`. Throws InputError for a bad product or data folder,
// render::RenderError when the machine cannot draw.
void writePaperReport(const std::string& dir, const PaperReportOptions& o, std::ostream& log);

// The first line of every report's index.md: how `reproduce` knows a folder
// it may replace.
inline constexpr const char* kPaperReportMarker =
    "<!-- written by asmplan reproduce: regenerate it, do not edit it by hand -->";

}  // namespace asmplan::app
