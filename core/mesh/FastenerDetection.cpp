#include "core/mesh/FastenerDetection.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/mesh/RayHits.hpp"

namespace asmplan {

namespace {

bool parallel(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return std::abs(a.dot(b)) > 0.99; }

int otherPart(const Contact& c, int i) { return c.a == i ? c.b : c.a; }

double diagonal(const TriangleMesh& m) { return m.bounds().diagonal().norm(); }

double width(const TriangleMesh& m, const Eigen::Vector3d& axis) {
  const Eigen::Vector3d u = axis.unitOrthogonal(), w = axis.cross(u);
  return std::max(extent(m, u), extent(m, w));
}

// Whether contact c (cylindrical, of part i) has its axis through i's bore
// rather than through its solid: i is a ring or sleeve around it.
bool onBore(const TriangleMesh& m, const Contact& c) { return !insideSolid(m, c.point, c.axis.unitOrthogonal()); }

// A nut's shape: the cylindrical contact `c` is on its bore, it is shorter
// along the axis than wide and at most six times as wide as the bore's
// radius (a plate the bolt passes through is far wider), and it sits on a
// face across the axis of another part at least twice its size. The
// seat's part, or -1.
int nutSeat(const std::vector<TriangleMesh>& meshes, const std::vector<Contact>& contacts, int i, const Contact& c) {
  const TriangleMesh& m = meshes[static_cast<std::size_t>(i)];
  const double w = width(m, c.axis);
  if (!onBore(m, c) || extent(m, c.axis) >= w || w > 6 * c.radius) return -1;
  for (const Contact& s : contacts) {
    if ((s.a != i && s.b != i) || s.kind != Contact::Planar || !parallel(s.axis, c.axis)) continue;
    const int seat = otherPart(s, i);
    if (seat != otherPart(c, i) && diagonal(m) < 0.5 * diagonal(meshes[static_cast<std::size_t>(seat)])) return seat;
  }
  return -1;
}

std::string looksLikeABolt(const std::string& name) {
  return name + " looks like a fastener (long along its axis, small, held about it by the parts it joins)";
}

}  // namespace

std::vector<int> Fasteners::parts() const {
  std::vector<int> out;
  for (std::size_t i = 0; i < role.size(); ++i)
    if (role[i] != None) out.push_back(static_cast<int>(i));
  return out;
}

int Fasteners::holding(const Contact& c) const {
  auto holds = [&](int f) {
    if (role[static_cast<std::size_t>(f)] == None) return false;
    // A head or a nut's face on the part it clamps (a seat); a face along
    // the axis is a side touch.
    if (c.kind == Contact::Planar) return parallel(c.axis, axis[static_cast<std::size_t>(f)]);
    return c.kind != Contact::Overlap;  // a shank, a thread, a head with its shank (an overlap is a fit or a defect)
  };
  const bool a = holds(c.a), b = holds(c.b);
  if (a && b) return role[static_cast<std::size_t>(c.a)] == Bolt ? c.a : c.b;
  return a ? c.a : b ? c.b : -1;
}

int Fasteners::seated(const Contact& c) const {
  if (c.kind != Contact::Planar) return -1;
  for (const int f : {c.a, c.b})
    if (role[static_cast<std::size_t>(f)] != None && parallel(c.axis, axis[static_cast<std::size_t>(f)])) return f;
  return -1;
}

std::string Fasteners::seatNote(int f, const std::vector<std::string>& names) const {
  const std::string& name = names[static_cast<std::size_t>(f)];
  if (role[static_cast<std::size_t>(f)] == Nut)
    return name + " looks like a nut (a ring on " + names[static_cast<std::size_t>(bolt[static_cast<std::size_t>(f)])] +
           ", seated on a face across its axis): its seat, screwed and rigid, holds once it is screwed on";
  return looksLikeABolt(name) + ": its head rests here, screwed, rigid";
}

std::string Fasteners::why(int f, const std::vector<std::string>& names) const {
  return looksLikeABolt(names[static_cast<std::size_t>(f)]) + ": screwed, rigid";
}

Fasteners findFasteners(const std::vector<TriangleMesh>& meshes, const std::vector<Contact>& contacts, double tolerance) {
  const int n = static_cast<int>(meshes.size());
  Fasteners out;
  out.role.assign(meshes.size(), Fasteners::None);
  out.axis.assign(meshes.size(), Eigen::Vector3d::UnitZ());
  out.bolt.assign(meshes.size(), -1);
  auto cylinders = [&](int i) {
    std::vector<const Contact*> cyl;
    for (const auto& c : contacts)
      if ((c.a == i || c.b == i) && c.kind == Contact::Cylindrical) cyl.push_back(&c);
    return cyl;
  };
  // Parts shaped and seated like nuts, on whatever holds them: they are not
  // the parts a bolt must be small beside.
  std::vector<char> nutLike(meshes.size(), 0);
  for (int i = 0; i < n; ++i)
    for (const Contact* c : cylinders(i)) nutLike[static_cast<std::size_t>(i)] |= nutSeat(meshes, contacts, i, *c) >= 0;

  for (int i = 0; i < n; ++i) {
    std::vector<const Contact*> cyl = cylinders(i);
    if (cyl.empty() || nutLike[static_cast<std::size_t>(i)]) continue;
    const Eigen::Vector3d axis = cyl[0]->axis;
    bool coaxial = true;
    for (const Contact* c : cyl) {
      const Eigen::Vector3d off = c->point - cyl[0]->point;
      const double across = (off - off.dot(axis) * axis).norm();
      coaxial = coaxial && parallel(c->axis, axis) && across < std::max(0.5 * cyl[0]->radius, 10 * tolerance);
    }
    // A head seated on a face across the axis holds a part too.
    std::vector<const Contact*> heads;
    for (const auto& c : contacts)
      if ((c.a == i || c.b == i) && c.kind == Contact::Planar && parallel(c.axis, axis)) heads.push_back(&c);
    if (!coaxial || cyl.size() + heads.size() < 2) continue;
    const TriangleMesh& m = meshes[static_cast<std::size_t>(i)];
    const double w = width(m, axis);
    bool small = true, inHoles = false;
    for (const auto* list : {&cyl, &heads})
      for (const Contact* c : *list) {
        const int other = otherPart(*c, i);
        if (!nutLike[static_cast<std::size_t>(other)]) small = small && diagonal(m) < 0.5 * diagonal(meshes[static_cast<std::size_t>(other)]);
      }
    // The contact is on its own outer surface: its axis runs through it (a
    // bolt whose head is far wider than its shank counts too).
    for (const Contact* c : cyl) inHoles = inHoles || c->radius > 0.3 * w || !onBore(m, *c);
    if (small && inHoles && extent(m, axis) >= 1.5 * w) {
      out.role[static_cast<std::size_t>(i)] = Fasteners::Bolt;
      out.axis[static_cast<std::size_t>(i)] = axis;
    }
  }
  for (int i = 0; i < n; ++i) {
    if (!nutLike[static_cast<std::size_t>(i)]) continue;
    for (const Contact* c : cylinders(i)) {
      const int b = otherPart(*c, i);
      if (out.role[static_cast<std::size_t>(b)] != Fasteners::Bolt || !parallel(c->axis, out.axis[static_cast<std::size_t>(b)]) ||
          nutSeat(meshes, contacts, i, *c) < 0)
        continue;
      out.role[static_cast<std::size_t>(i)] = Fasteners::Nut;
      out.axis[static_cast<std::size_t>(i)] = out.axis[static_cast<std::size_t>(b)];
      out.bolt[static_cast<std::size_t>(i)] = b;
      break;
    }
  }
  return out;
}

}  // namespace asmplan
