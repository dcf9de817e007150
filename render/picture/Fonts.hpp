// The fonts every picture, diagram and panel is drawn with, found in one
// place: DejaVu Sans, regular and bold, as Debian's fonts-dejavu-core
// installs them. Text is placed by their metrics, so a golden image holds
// for one version of these files: `fontsDescription` names the version read
// from the files themselves, which the golden tests compare with the one the
// goldens were drawn with.
#pragma once

#include <string>

namespace asmplan::render {

enum class FontFace { Regular, Bold };

// The font file's path. Throws RenderError, naming the file and its package,
// when it is missing or is not a TrueType font.
const std::string& fontPath(FontFace face);

// "DejaVu Sans Version 2.37; DejaVu Sans Bold Version 2.37": each file's
// full name and version, from its name table. Throws as fontPath does.
std::string fontsDescription();

// The full name and version in a TrueType file's name table ("DejaVu Sans
// Version 2.37"), or "" when the file is not a TrueType font.
std::string trueTypeName(const std::string& path);

}  // namespace asmplan::render
