#include "core/mesh/PlyLayout.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <vector>

#include "core/support/ByteSize.hpp"
#include "core/support/FileKinds.hpp"

namespace asmplan {

namespace {

// The size in bytes of a PLY scalar type; 0 when the name is unknown.
int typeBytes(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" || type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

struct Property {
  int bytes = 0;       // a scalar's size, or a list's item size
  int countBytes = 0;  // a list's count size; 0 for a scalar
  bool countSigned = false;
  bool indices = false;  // a face's vertex indices
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

std::string plural(std::uint64_t n, const std::string& what) { return std::to_string(n) + " " + what; }

class Walk {
 public:
  Walk(std::FILE* f, std::uint64_t size, std::uint64_t at) : f_(f), left_(size - at) {}

  // Binary: the next `bytes` bytes as an unsigned (or sign-extended) number.
  bool number(int bytes, bool bigEndian, bool isSigned, std::int64_t& out) {
    unsigned char b[8];
    if (static_cast<std::uint64_t>(bytes) > left_ || std::fread(b, 1, static_cast<std::size_t>(bytes), f_) != static_cast<std::size_t>(bytes))
      return false;
    left_ -= static_cast<std::uint64_t>(bytes);
    std::uint64_t v = 0;
    for (int k = 0; k < bytes; ++k) v = (v << 8) | b[bigEndian ? k : bytes - 1 - k];
    if (isSigned && bytes < 8 && (v >> (8 * bytes - 1)) != 0) v |= ~std::uint64_t{0} << (8 * bytes);
    out = static_cast<std::int64_t>(v);
    return true;
  }
  bool skip(std::uint64_t bytes) {
    if (bytes > left_) return false;
    left_ -= bytes;
    return std::fseek(f_, static_cast<long>(bytes), SEEK_CUR) == 0;
  }
  // ASCII: the next whitespace-separated token.
  bool token(std::string& out) {
    out.clear();
    for (int c; left_ > 0 && (c = std::getc(f_)) != EOF;) {
      --left_;
      const bool space = c == ' ' || c == '\t' || c == '\r' || c == '\n';
      if (space && !out.empty()) break;
      if (!space) out += static_cast<char>(c);
    }
    return !out.empty();
  }
  std::uint64_t left() const { return left_; }

 private:
  std::FILE* f_;
  std::uint64_t left_;
};

}  // namespace

PlyLayout checkPlyLayout(const std::string& path) {
  PlyLayout out;
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) return out;
  std::FILE* f = file.get();
  // The header: lines up to end_header, at most 64 KiB of them.
  std::string header;
  bool ended = false;
  for (int c; !ended && header.size() < (64u << 10) && (c = std::getc(f)) != EOF;) {
    header += static_cast<char>(c);
    const std::size_t n = header.size();
    // "end_header" alone on its line.
    ended = c == '\n' && ((n >= 12 && header.compare(n - 12, 11, "\nend_header") == 0) ||
                          (n >= 13 && header.compare(n - 13, 12, "\nend_header\r") == 0));
  }
  // The mesh reader takes a file for PLY by its extension.
  if (header.compare(0, 3, "ply") != 0 && lowerExtension(path) != ".ply") return out;
  out.isPly = true;
  const std::string invalid = "the PLY header is not valid: ";
  if (header.compare(0, 4, "ply\n") != 0 && header.compare(0, 5, "ply\r\n") != 0) {
    out.problem = invalid + "its first line is not \"ply\"";
    return out;
  }
  if (!ended) {
    out.problem = invalid + "it has no end_header line in its first 64 KiB";
    return out;
  }
  // Text only: assimp's reader looped for ever on a control character
  // before end_header (found by fuzzing).
  for (std::size_t k = 0, line = 1; k < header.size(); ++k) {
    const auto c = static_cast<unsigned char>(header[k]);
    if (c == '\n') ++line;
    if (c < 0x20 && c != '\n' && c != '\r' && c != '\t') {
      out.problem = invalid + "line " + std::to_string(line) + " holds a control character";
      return out;
    }
  }
  std::fseek(f, 0, SEEK_END);
  const long end = std::ftell(f);
  if (end < 0) return out;
  const auto size = static_cast<std::uint64_t>(end);
  std::fseek(f, static_cast<long>(header.size()), SEEK_SET);

  std::istringstream lines(header);
  std::string line, format;
  std::vector<Element> elements;
  for (int number = 1; std::getline(lines, line); ++number) {
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (number == 1 || word.empty() || word == "comment" || word == "obj_info" || word == "end_header") {
      continue;
    } else if (word == "format") {
      words >> format;
    } else if (word == "element") {
      Element e;
      std::string count;
      words >> e.name >> count;
      if (e.name.empty() || count.empty() || count.find_first_not_of("0123456789") != std::string::npos) {
        out.problem = invalid + "line " + std::to_string(number) + " is not \"element NAME COUNT\"";
        return out;
      }
      e.count = std::strtoull(count.c_str(), nullptr, 10);  // saturates
      if (e.count > size)
        out.problem = "the PLY header declares " + plural(e.count, e.name) + " elements, more than a file of " +
                      byteSizeText(static_cast<double>(size)) + " can hold";
      if (e.name == "face") out.faces = e.count;
      elements.push_back(e);
    } else if (word == "property") {
      if (elements.empty()) {
        out.problem = invalid + "line " + std::to_string(number) + " is a property before any element";
        return out;
      }
      std::string type, countType, itemType;
      words >> type;
      Property p;
      if (type == "list") {
        std::string name;
        words >> countType >> itemType >> name;
        p.indices = elements.back().name == "face" && (name == "vertex_indices" || name == "vertex_index");
        p.countBytes = typeBytes(countType);
        p.countSigned = countType == "char" || countType == "int8" || countType == "short" || countType == "int16" ||
                        countType == "int" || countType == "int32";
        p.bytes = typeBytes(itemType);
      } else {
        p.bytes = typeBytes(type);
      }
      if (p.bytes == 0 || (type == "list" && p.countBytes == 0)) {
        out.problem = invalid + "line " + std::to_string(number) + " has an unknown property type";
        return out;
      }
      elements.back().properties.push_back(p);
    } else {
      out.problem = invalid + "line " + std::to_string(number) + " starts with \"" + word.substr(0, 40) + "\"";
      return out;
    }
  }
  if (!out.problem.empty()) return out;
  const bool binary = format == "binary_little_endian" || format == "binary_big_endian";
  if (!binary && format != "ascii") {
    out.problem = invalid + "its format is not ascii, binary_little_endian or binary_big_endian";
    return out;
  }
  const bool bigEndian = format == "binary_big_endian";

  // A face without vertices: assimp's triangulation aborts the process on
  // one (found by fuzzing), so it is refused here. So is, in an ASCII file, a
  // value that is not a number: assimp reads the bytes of a face's list that
  // are not digits as no index at all, and aborts on the face it drops (found
  // by fuzzing too).
  auto isNumber = [](const std::string& t) {
    char* rest = nullptr;
    std::strtod(t.c_str(), &rest);
    return !t.empty() && rest == t.c_str() + t.size();
  };
  auto notANumber = [](const std::string& element, std::uint64_t row, const std::string& t) {
    std::string shown;
    for (char c : t.substr(0, 40)) shown += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
    return "the PLY " + element + " " + std::to_string(row + 1) + " has a value \"" + shown + "\" that is not a number";
  };
  auto emptyFace = [](std::uint64_t row) { return "the PLY face " + std::to_string(row + 1) + " lists no vertices"; };
  Walk walk(f, size, header.size());
  std::string tok;
  for (const Element& e : elements) {
    bool hasList = false;
    std::uint64_t rowBytes = 0;
    for (const Property& p : e.properties) {
      hasList = hasList || p.countBytes > 0;
      rowBytes += static_cast<std::uint64_t>(p.bytes);
    }
    if (e.properties.empty()) continue;
    const std::string ends = "the PLY file ends inside its " + plural(e.count, e.name) +
                             " elements (the header declares more than the file holds)";
    if (binary && !hasList) {
      if (rowBytes * e.count > walk.left() || !walk.skip(rowBytes * e.count)) {
        out.problem = ends;
        return out;
      }
      continue;
    }
    for (std::uint64_t row = 0; row < e.count; ++row)
      for (const Property& p : e.properties) {
        std::int64_t n = 1;
        if (binary) {
          if (p.countBytes > 0 && !walk.number(p.countBytes, bigEndian, p.countSigned, n)) {
            out.problem = ends;
            return out;
          }
          if (n < 0) {
            out.problem = "the PLY " + e.name + " " + std::to_string(row + 1) + "'s list length \"" +
                          std::to_string(n) + "\" is not a count";
            return out;
          }
          if (n == 0 && p.indices) {
            out.problem = emptyFace(row);
            return out;
          }
          if (static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(p.bytes) > walk.left()) {
            out.problem = "the PLY " + e.name + " " + std::to_string(row + 1) + " lists " + std::to_string(n) +
                          " items, more than the rest of the file holds";
            return out;
          }
          if (!walk.skip(static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(p.bytes))) {
            out.problem = ends;
            return out;
          }
          continue;
        }
        if (!walk.token(tok)) {
          out.problem = ends;
          return out;
        }
        if (p.countBytes == 0) {
          if (!isNumber(tok)) {
            out.problem = notANumber(e.name, row, tok);
            return out;
          }
          continue;
        }
        char* rest = nullptr;
        const long long length = std::strtoll(tok.c_str(), &rest, 10);
        if (rest == tok.c_str() || *rest != '\0' || length < 0) {
          out.problem = "the PLY " + e.name + " " + std::to_string(row + 1) + "'s list length \"" + tok.substr(0, 40) +
                        "\" is not a count";
          return out;
        }
        if (length == 0 && p.indices) {
          out.problem = emptyFace(row);
          return out;
        }
        // Each item is a token and a separator: at least two bytes.
        if (static_cast<std::uint64_t>(length) > (walk.left() + 1) / 2) {
          out.problem = "the PLY " + e.name + " " + std::to_string(row + 1) + " lists " + std::to_string(length) +
                        " items, more than the rest of the file holds";
          return out;
        }
        for (long long k = 0; k < length; ++k) {
          if (!walk.token(tok)) {
            out.problem = ends;
            return out;
          }
          if (!isNumber(tok)) {
            out.problem = notANumber(e.name, row, tok);
            return out;
          }
        }
      }
  }
  return out;
}

}  // namespace asmplan
