#include "render/picture/ProductScene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <osg/CullFace>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Material>

#include "core/mesh/MeshQuality.hpp"

namespace asmplan::render {

namespace {

osg::ref_ptr<osg::Node> partNode(const Part& part) {
  auto geode = osg::ref_ptr<osg::Geode>(new osg::Geode);
  if (!part.mesh) return geode;
  // Shading with creases: the triangles around a vertex share it, with their
  // mean normal, when they lie within 30 degrees of each other (flat faces
  // and cylinders look smooth), and meet at a sharp edge otherwise
  // (machined edges stay crisp). Shared vertices are also far fewer to
  // transform than three per triangle.
  const TriangleMesh& m = *part.mesh;
  const double creaseCos = std::cos(30.0 * 3.14159265358979323846 / 180.0);
  std::vector<Eigen::Vector3d> world(m.vertices.size()), faceNormal(m.triangles.size()), faceArea(m.triangles.size());
  for (std::size_t i = 0; i < m.vertices.size(); ++i) world[i] = part.pose * m.vertices[i];
  std::vector<std::vector<std::uint32_t>> around(m.vertices.size());  // corners (3 t + k) at each vertex
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    const Eigen::Vector3d n = (world[tri[1]] - world[tri[0]]).cross(world[tri[2]] - world[tri[0]]);
    faceArea[t] = n;  // area-weighted
    faceNormal[t] = n.norm() > 0 ? n.normalized() : Eigen::Vector3d::UnitZ();
    for (std::uint32_t k = 0; k < 3; ++k) around[tri[k]].push_back(static_cast<std::uint32_t>(3 * t + k));
  }
  auto vertices = osg::ref_ptr<osg::Vec3Array>(new osg::Vec3Array);
  auto normals = osg::ref_ptr<osg::Vec3Array>(new osg::Vec3Array);
  auto indices = osg::ref_ptr<osg::DrawElementsUInt>(new osg::DrawElementsUInt(GL_TRIANGLES, m.triangles.size() * 3));
  struct Group {
    Eigen::Vector3d first, sum;
    std::vector<std::uint32_t> corners;
  };
  std::vector<Group> groups;
  for (std::size_t v = 0; v < m.vertices.size(); ++v) {
    groups.clear();
    for (std::uint32_t corner : around[v]) {
      const std::size_t t = corner / 3;
      auto g = std::find_if(groups.begin(), groups.end(), [&](const Group& x) { return x.first.dot(faceNormal[t]) >= creaseCos; });
      if (g == groups.end()) {
        groups.push_back({faceNormal[t], Eigen::Vector3d::Zero(), {}});
        g = groups.end() - 1;
      }
      g->sum += faceArea[t];
      g->corners.push_back(corner);
    }
    for (const Group& g : groups) {
      const Eigen::Vector3d n = g.sum.norm() > 0 ? g.sum.normalized() : g.first;
      const auto index = static_cast<unsigned>(vertices->size());
      vertices->push_back(osg::Vec3(static_cast<float>(world[v].x()), static_cast<float>(world[v].y()), static_cast<float>(world[v].z())));
      normals->push_back(osg::Vec3(static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())));
      for (std::uint32_t corner : g.corners) (*indices)[corner] = index;
    }
  }
  auto geom = osg::ref_ptr<osg::Geometry>(new osg::Geometry);
  geom->setUseDisplayList(false);
  geom->setUseVertexBufferObjects(true);
  geom->setVertexArray(vertices.get());
  geom->setNormalArray(normals.get(), osg::Array::BIND_PER_VERTEX);
  geom->addPrimitiveSet(indices.get());
  auto material = osg::ref_ptr<osg::Material>(new osg::Material);
  const osg::Vec4 colour(part.colour[0], part.colour[1], part.colour[2], 1.0f);
  material->setDiffuse(osg::Material::FRONT_AND_BACK, colour);
  material->setAmbient(osg::Material::FRONT_AND_BACK, colour * 0.35f);
  material->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0.25f, 0.25f, 0.25f, 1.0f));
  material->setShininess(osg::Material::FRONT_AND_BACK, 32.0f);
  geom->getOrCreateStateSet()->setAttributeAndModes(material.get());
  // A closed surface facing outward shows only its front faces: culling the
  // back ones halves what llvmpipe rasterises (an open or inside-out mesh
  // keeps both sides).
  const MeshQuality q = meshQuality(m);
  if (q.closed() && q.volume > 0) {
    geom->getOrCreateStateSet()->setAttributeAndModes(new osg::CullFace(osg::CullFace::BACK), osg::StateAttribute::ON);
  }
  geode->addDrawable(geom.get());
  return geode;
}

}  // namespace

ProductScene::ProductScene(const Product& p) {
  for (const auto& part : p.parts) {
    parts_.push_back(partNode(part));
    std::vector<Eigen::Vector3d> pts;
    if (part.mesh) {
      const std::size_t step = std::max<std::size_t>(1, part.mesh->vertices.size() / 4000);
      for (std::size_t i = 0; i < part.mesh->vertices.size(); i += step) pts.push_back(part.pose * part.mesh->vertices[i]);
      // the bounding box corners keep the frame from cutting off thinned extremes
      const Eigen::AlignedBox3d b = part.mesh->bounds();
      for (int k = 0; k < 8; ++k) pts.push_back(part.pose * b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
    }
    hull_.push_back(std::move(pts));
  }
}

osg::ref_ptr<osg::Group> ProductScene::subassembly(const PartSet& s) const {
  auto g = osg::ref_ptr<osg::Group>(new osg::Group);
  s.forEach([&](int i) {
    if (i < partCount()) g->addChild(parts_[static_cast<std::size_t>(i)].get());
  });
  return g;
}

Eigen::Vector3d ProductScene::viewDirection() { return Eigen::Vector3d(-0.55, 0.8, -0.45).normalized(); }

double ProductScene::halfSize(const PartSet& s) const {
  const Eigen::Vector3d d = viewDirection();
  const Eigen::Vector3d right = d.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d up = right.cross(d).normalized();
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  s.forEach([&](int i) {
    if (i >= partCount()) return;
    for (const auto& p : hull_[static_cast<std::size_t>(i)]) {
      const double c[2] = {p.dot(right), p.dot(up)};
      for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], c[k]), hi[k] = std::max(hi[k], c[k]);
    }
  });
  return lo[0] > hi[0] ? 1 : std::max({(hi[0] - lo[0]) / 2, (hi[1] - lo[1]) / 2, 1e-6});
}

void ProductScene::frame(const PartSet& s, double aspect, osg::Matrixd& view, osg::Matrixd& projection,
                         double margin, double halfSize) const {
  const Eigen::Vector3d d = viewDirection();
  const Eigen::Vector3d up0(0, 0, 1);
  const Eigen::Vector3d right = d.cross(up0).normalized();
  const Eigen::Vector3d up = right.cross(d).normalized();
  double lo[3] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                  std::numeric_limits<double>::max()};
  double hi[3] = {-lo[0], -lo[1], -lo[2]};
  bool any = false;
  s.forEach([&](int i) {
    if (i >= partCount()) return;
    for (const auto& p : hull_[static_cast<std::size_t>(i)]) {
      const double c[3] = {p.dot(right), p.dot(up), p.dot(d)};
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], c[k]), hi[k] = std::max(hi[k], c[k]);
      any = true;
    }
  });
  if (!any) {
    for (int k = 0; k < 3; ++k) lo[k] = -1, hi[k] = 1;
  }
  const Eigen::Vector3d centre = right * (lo[0] + hi[0]) / 2 + up * (lo[1] + hi[1]) / 2 + d * (lo[2] + hi[2]) / 2;
  double halfW = std::max((hi[0] - lo[0]) / 2, 1e-6), halfH = std::max((hi[1] - lo[1]) / 2, 1e-6);
  if (halfSize > 0) halfW = halfH = halfSize;
  if (halfW / halfH < aspect) halfW = halfH * aspect;
  else halfH = halfW / aspect;
  halfW *= 1 + 2 * margin;
  halfH *= 1 + 2 * margin;
  const double depth = std::max(hi[2] - lo[2], 1e-6);
  const Eigen::Vector3d eye = centre - d * depth * 2;
  view.makeLookAt(osg::Vec3d(eye.x(), eye.y(), eye.z()), osg::Vec3d(centre.x(), centre.y(), centre.z()),
                  osg::Vec3d(up.x(), up.y(), up.z()));
  projection.makeOrtho(-halfW, halfW, -halfH, halfH, depth * 0.5, depth * 3.5);
}

}  // namespace asmplan::render
