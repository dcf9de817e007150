#include "core/model/PartSetSyntax.hpp"

#include "core/support/InputError.hpp"

namespace asmplan {

std::string trimmed(const std::string& text) {
  const std::size_t a = text.find_first_not_of(" \t");
  if (a == std::string::npos) return {};
  const std::size_t b = text.find_last_not_of(" \t");
  return text.substr(a, b - a + 1);
}

std::vector<std::string> splitTrimmed(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(separator, start);
    out.push_back(trimmed(text.substr(start, end == std::string::npos ? std::string::npos : end - start)));
    if (end == std::string::npos) return out;
    start = end + 1;
  }
}

PartSet parsePartSet(const Product& p, const std::string& text, const std::string& source,
                     const std::string& place) {
  PartSet s;
  if (trimmed(text).empty()) throw InputError(source, place, "empty part set: name one part or more, as a+b");
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find('+', start);
    // Spaces around a name are ignored ("cap + stick"), unless they are part of it.
    const std::string written = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const std::string name = p.partIndex(written) >= 0 ? written : trimmed(written);
    if (name.empty()) throw InputError(source, place, "empty part name in \"" + text + "\"");
    const int i = p.partIndex(name);
    if (i < 0) throw InputError(source, place, "unknown part \"" + name + "\" in \"" + text + "\"" + p.partNameHint(name));
    if (s.test(i)) throw InputError(source, place, "part \"" + name + "\" is named twice in \"" + text + "\"");
    s.set(i);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return s;
}

std::pair<PartSet, PartSet> parseSplit(const Product& p, const std::string& text,
                                       const std::string& source, const std::string& place) {
  const std::size_t bar = text.find('|');
  if (bar == std::string::npos || text.find('|', bar + 1) != std::string::npos)
    throw InputError(source, place, "a split is written A|B with exactly one '|', got \"" + text + "\"");
  if (trimmed(text.substr(0, bar)).empty() || trimmed(text.substr(bar + 1)).empty())
    throw InputError(source, place, "a side of the split \"" + text + "\" is empty");
  const PartSet a = parsePartSet(p, text.substr(0, bar), source, place);
  const PartSet b = parsePartSet(p, text.substr(bar + 1), source, place);
  if (a.intersects(b))
    throw InputError(source, place, "the two sides of \"" + text + "\" share " + p.partSetName(a & b));
  return {a, b};
}

std::vector<PartSet> parseConfiguration(const Product& p, const std::string& text, const std::string& source,
                                        const std::string& place) {
  std::vector<PartSet> blocks;
  PartSet seen;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(',', start);
    const std::string block = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (trimmed(block).empty()) throw InputError(source, place, "empty block in \"" + text + "\"");
    const PartSet b = parsePartSet(p, block, source, place);
    if (b.intersects(seen))
      throw InputError(source, place, p.partSetName(b & seen) + " appears in more than one block of \"" + text + "\"");
    seen |= b;
    blocks.push_back(b);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  const PartSet missing = p.allParts().minus(seen);
  if (missing.any())
    throw InputError(source, place, "the configuration leaves out " + p.partSetName(missing) +
                                        " (every part must be in exactly one block)");
  return blocks;
}

}  // namespace asmplan
