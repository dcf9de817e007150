#include "render/picture/PictureOsg.hpp"

#include <algorithm>
#include <cmath>

#include <osg/BlendFunc>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LineWidth>
#include <osg/MatrixTransform>
#include <osg/Texture2D>
#include <osgDB/Options>
#include <osgText/Font>
#include <osgText/Text>

#include "render/gl/OffscreenRenderer.hpp"
#include "render/picture/Fonts.hpp"

namespace asmplan::render {

namespace {

// A font of its own for each picture, not osgDB's shared cached one: the
// glyphs a picture draws then lie in its own texture atlas, in the same
// places however many pictures the process drew before, so a picture's
// pixels do not depend on what else was drawn (asmplan reproduce draws many
// in one run, and each must equal the one its own command draws).
osg::ref_ptr<osgText::Font> freshFont(const std::string& file) {
  auto options = osg::ref_ptr<osgDB::Options>(new osgDB::Options);
  options->setObjectCacheHint(osgDB::Options::CACHE_NONE);
  return osgText::readRefFontFile(file, options.get());
}

osg::Vec4 vec(const Colour& c) { return osg::Vec4(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f); }

osg::ref_ptr<osg::Geometry> coloured(osg::Vec3Array* v, const Colour& c, GLenum mode) {
  auto g = osg::ref_ptr<osg::Geometry>(new osg::Geometry);
  g->setUseDisplayList(false);
  g->setVertexArray(v);
  auto colours = osg::ref_ptr<osg::Vec4Array>(new osg::Vec4Array);
  colours->push_back(vec(c));
  g->setColorArray(colours.get(), osg::Array::BIND_OVERALL);
  g->addPrimitiveSet(new osg::DrawArrays(mode, 0, static_cast<GLsizei>(v->size())));
  return g;
}

// A polyline as a strip of quads (exact width, mitre-free joints), which
// looks the same whatever the driver's wide-line support.
osg::ref_ptr<osg::Geometry> thickLine(const std::vector<Point>& pts, double width, const Colour& c) {
  auto v = osg::ref_ptr<osg::Vec3Array>(new osg::Vec3Array);
  const double h = width / 2;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double dx = pts[i + 1].x - pts[i].x, dy = pts[i + 1].y - pts[i].y, len = std::hypot(dx, dy);
    if (len <= 0) continue;
    const double nx = -dy / len * h, ny = dx / len * h;
    const osg::Vec3 a(static_cast<float>(pts[i].x + nx), static_cast<float>(pts[i].y + ny), 0),
        b(static_cast<float>(pts[i].x - nx), static_cast<float>(pts[i].y - ny), 0),
        cc(static_cast<float>(pts[i + 1].x - nx), static_cast<float>(pts[i + 1].y - ny), 0),
        d(static_cast<float>(pts[i + 1].x + nx), static_cast<float>(pts[i + 1].y + ny), 0);
    for (const auto& p : {a, b, cc, a, cc, d}) v->push_back(p);
    // round the joint with a small fan
    const int fan = 8;
    for (int k = 0; k < fan; ++k) {
      const double t0 = 2 * M_PI * k / fan, t1 = 2 * M_PI * (k + 1) / fan;
      v->push_back(osg::Vec3(static_cast<float>(pts[i + 1].x), static_cast<float>(pts[i + 1].y), 0));
      v->push_back(osg::Vec3(static_cast<float>(pts[i + 1].x + h * std::cos(t0)),
                             static_cast<float>(pts[i + 1].y + h * std::sin(t0)), 0));
      v->push_back(osg::Vec3(static_cast<float>(pts[i + 1].x + h * std::cos(t1)),
                             static_cast<float>(pts[i + 1].y + h * std::sin(t1)), 0));
    }
  }
  return coloured(v.get(), c, GL_TRIANGLES);
}

osg::ref_ptr<osg::Geometry> rect(double x, double y, double w, double h, const Colour& c) {
  auto v = osg::ref_ptr<osg::Vec3Array>(new osg::Vec3Array);
  const float x0 = static_cast<float>(x), y0 = static_cast<float>(y), x1 = static_cast<float>(x + w),
              y1 = static_cast<float>(y + h);
  for (const auto& p : {osg::Vec3(x0, y0, 0), osg::Vec3(x1, y0, 0), osg::Vec3(x1, y1, 0), osg::Vec3(x0, y0, 0),
                        osg::Vec3(x1, y1, 0), osg::Vec3(x0, y1, 0)})
    v->push_back(p);
  return coloured(v.get(), c, GL_TRIANGLES);
}

osg::ref_ptr<osg::Geometry> bitmap(const Picture::Bitmap& b, const Image& img) {
  auto g = osg::createTexturedQuadGeometry(osg::Vec3(static_cast<float>(b.x), static_cast<float>(b.y), 0),
                                           osg::Vec3(static_cast<float>(b.w), 0, 0),
                                           osg::Vec3(0, static_cast<float>(b.h), 0), 0, 1, 1, 0);
  auto image = osg::ref_ptr<osg::Image>(new osg::Image);
  auto* data = new unsigned char[img.rgba.size()];
  std::copy(img.rgba.begin(), img.rgba.end(), data);
  image->setImage(img.width, img.height, 1, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, data, osg::Image::USE_NEW_DELETE);
  auto tex = osg::ref_ptr<osg::Texture2D>(new osg::Texture2D(image.get()));
  tex->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR);
  tex->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
  tex->setResizeNonPowerOfTwoHint(false);
  tex->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
  tex->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
  g->getOrCreateStateSet()->setTextureAttributeAndModes(0, tex.get());
  g->setUseDisplayList(false);
  return g;
}

}  // namespace

osg::ref_ptr<osg::Node> pictureNode(const Picture& picture, double pixelsPerPoint, int firstBin) {
  auto root = osg::ref_ptr<osg::Geode>(new osg::Geode);
  osg::StateSet* ss = root->getOrCreateStateSet();
  ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE);
  ss->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
  ss->setMode(GL_BLEND, osg::StateAttribute::ON);
  ss->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
  ss->setRenderBinDetails(0, "RenderBin");  // paint in order, no depth sorting
  int order = firstBin;
  osg::ref_ptr<osgText::Font> regular, bold;
  auto add = [&](osg::Drawable* d) {
    d->getOrCreateStateSet()->setRenderBinDetails(order++, "RenderBin");
    root->addDrawable(d);
  };
  for (const auto& item : picture.items) {
    if (const auto* rc = std::get_if<Picture::Rect>(&item)) {
      if (rc->filled) add(rect(rc->x, rc->y, rc->w, rc->h, rc->fill).get());
      if (rc->strokeWidth > 0) {
        const std::vector<Point> outline{{rc->x, rc->y}, {rc->x + rc->w, rc->y}, {rc->x + rc->w, rc->y + rc->h},
                                         {rc->x, rc->y + rc->h}, {rc->x, rc->y}};
        add(thickLine(outline, rc->strokeWidth, rc->stroke).get());
      }
    } else if (const auto* ln = std::get_if<Picture::Line>(&item)) {
      add(thickLine(ln->points, ln->width, ln->colour).get());
    } else if (const auto* tx = std::get_if<Picture::Text>(&item)) {
      auto t = osg::ref_ptr<osgText::Text>(new osgText::Text);
      osg::ref_ptr<osgText::Font>& font = tx->bold ? bold : regular;
      if (!font) font = freshFont(fontPath(tx->bold ? FontFace::Bold : FontFace::Regular));
      t->setFont(font.get());
      const unsigned res = static_cast<unsigned>(std::clamp(tx->size * pixelsPerPoint, 8.0, 256.0));
      t->setFontResolution(res, res);
      t->setCharacterSize(static_cast<float>(tx->size));
      t->setCharacterSizeMode(osgText::Text::OBJECT_COORDS);
      t->setAlignment(tx->align == Picture::Align::Left     ? osgText::Text::LEFT_BASE_LINE
                      : tx->align == Picture::Align::Centre ? osgText::Text::CENTER_BASE_LINE
                                                            : osgText::Text::RIGHT_BASE_LINE);
      t->setPosition(osg::Vec3(static_cast<float>(tx->x), static_cast<float>(tx->y), 0));
      t->setColor(vec(tx->colour));
      t->setText(tx->text, osgText::String::ENCODING_UTF8);
      add(t.get());
    } else if (const auto* bm = std::get_if<Picture::Bitmap>(&item)) {
      add(bitmap(*bm, picture.images[static_cast<std::size_t>(bm->image)]).get());
    }
  }
  return root;
}

Image rasterize(const Picture& picture, double scale, int supersample) {
  const int w = std::max(1, static_cast<int>(std::lround(picture.width * scale)));
  const int h = std::max(1, static_cast<int>(std::lround(picture.height * scale)));
  OffscreenRenderer r(w, h, supersample);
  osg::Camera* cam = r.camera();
  cam->setProjectionMatrixAsOrtho2D(0, picture.width, 0, picture.height);
  cam->setViewMatrix(osg::Matrixd::identity());
  cam->setClearColor(vec(picture.background));
  const osg::ref_ptr<osg::Node> root = pictureNode(picture, scale * supersample);
  return r.render(root.get());
}

}  // namespace asmplan::render
