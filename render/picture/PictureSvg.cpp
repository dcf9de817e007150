#include "render/picture/PictureSvg.hpp"

#include <sstream>

namespace asmplan::render {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string rgb(const Colour& c) {
  std::ostringstream os;
  os << "rgb(" << int(c.r) << "," << int(c.g) << "," << int(c.b) << ")";
  return os.str();
}

std::string base64(const std::string& bytes) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += t[v >> 18 & 63], out += t[v >> 12 & 63], out += t[v >> 6 & 63], out += t[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += t[v >> 18 & 63], out += t[v >> 12 & 63], out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += t[v >> 18 & 63], out += t[v >> 12 & 63], out += t[v >> 6 & 63], out += '=';
  }
  return out;
}

}  // namespace

std::string pictureSvg(const Picture& pic, const std::string& title) {
  std::ostringstream os;
  os.precision(2);
  os << std::fixed;
  const double H = pic.height;
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
     << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" version=\"1.1\" width=\""
     << pic.width << "pt\" height=\"" << pic.height << "pt\" viewBox=\"0 0 " << pic.width << " " << pic.height << "\">\n"
     << "<title>" << escape(title) << "</title>\n"
     << "<rect x=\"0\" y=\"0\" width=\"" << pic.width << "\" height=\"" << pic.height << "\" fill=\"" << rgb(pic.background)
     << "\"/>\n";
  for (const auto& item : pic.items) {
    if (const auto* r = std::get_if<Picture::Rect>(&item)) {
      os << "<rect x=\"" << r->x << "\" y=\"" << H - r->y - r->h << "\" width=\"" << r->w << "\" height=\"" << r->h
         << "\" fill=\"" << (r->filled ? rgb(r->fill) : "none") << "\"";
      if (r->filled && r->fill.a < 255) os << " fill-opacity=\"" << r->fill.a / 255.0 << "\"";
      if (r->strokeWidth > 0) os << " stroke=\"" << rgb(r->stroke) << "\" stroke-width=\"" << r->strokeWidth << "\"";
      os << "/>\n";
    } else if (const auto* l = std::get_if<Picture::Line>(&item)) {
      os << "<polyline fill=\"none\" stroke=\"" << rgb(l->colour) << "\" stroke-width=\"" << l->width
         << "\" stroke-linecap=\"round\" stroke-linejoin=\"round\" points=\"";
      for (const auto& p : l->points) os << p.x << "," << H - p.y << " ";
      os << "\"/>\n";
    } else if (const auto* t = std::get_if<Picture::Text>(&item)) {
      const char* anchor = t->align == Picture::Align::Left ? "start" : t->align == Picture::Align::Centre ? "middle" : "end";
      os << "<text x=\"" << t->x << "\" y=\"" << H - t->y << "\" font-family=\"DejaVu Sans, sans-serif\" font-size=\""
         << t->size << "\" text-anchor=\"" << anchor << "\" fill=\"" << rgb(t->colour) << "\""
         << (t->bold ? " font-weight=\"bold\"" : "") << ">" << escape(t->text) << "</text>\n";
    } else if (const auto* b = std::get_if<Picture::Bitmap>(&item)) {
      os << "<image x=\"" << b->x << "\" y=\"" << H - b->y - b->h << "\" width=\"" << b->w << "\" height=\"" << b->h
         << "\" xlink:href=\"data:image/png;base64," << base64(encodePng(pic.images[static_cast<std::size_t>(b->image)]))
         << "\"/>\n";
    }
  }
  os << "</svg>\n";
  return os.str();
}

}  // namespace asmplan::render
