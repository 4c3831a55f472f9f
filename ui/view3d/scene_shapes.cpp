#include "view3d/scene_shapes.hpp"

#include <cmath>
#include <numbers>
#include <osg/LineWidth>

namespace rrw::ui::shapes {
namespace {

// A rotation taking +z to `axis`, then a translation to `origin`.
osg::Matrix alongAxis(const osg::Vec3& axis, const osg::Vec3& origin) {
  osg::Quat q;
  q.makeRotate(osg::Vec3(0, 0, 1), axis);
  return osg::Matrix::rotate(q) * osg::Matrix::translate(origin);
}

osg::Vec3 turned(const osg::Vec3& n, const osg::Matrix& m) {
  osg::Vec3 out = osg::Matrix::transform3x3(n, m);
  out.normalize();
  return out;
}

}  // namespace

void Mesh::triangle(const osg::Vec3& a, const osg::Vec3& b, const osg::Vec3& c, const osg::Vec3& na,
                    const osg::Vec3& nb, const osg::Vec3& nc) {
  const auto first = static_cast<GLuint>(vertices_.size());
  vertices_.insert(vertices_.end(), {a, b, c});
  normals_.insert(normals_.end(), {na, nb, nc});
  indices_.insert(indices_.end(), {first, first + 1, first + 2});
}

void Mesh::quad(const osg::Vec3& a, const osg::Vec3& b, const osg::Vec3& c, const osg::Vec3& d,
                const osg::Vec3& n) {
  triangle(a, b, c, n, n, n);
  triangle(a, c, d, n, n, n);
}

void Mesh::lathe(std::span<const osg::Vec2> profile, int segments) {
  // Each profile edge gets its own normal, so the corners of a wheel's rim and flange stay sharp
  // while the surface is smooth around the axis.
  for (std::size_t i = 0; i + 1 < profile.size(); ++i) {
    const osg::Vec2 a = profile[i], b = profile[i + 1];
    const osg::Vec2 t = b - a;
    if (t.length2() == 0) continue;
    osg::Vec2 n(-t.y(), t.x());  // (axial, radial) normal, the solid on the right
    n.normalize();
    // One ring of vertices at each end of the edge, shared by the triangles between them.
    const auto first = static_cast<GLuint>(vertices_.size());
    for (int k = 0; k <= segments; ++k) {
      const double phi = 2 * std::numbers::pi * k / segments;
      const auto c = static_cast<float>(std::cos(phi)), s = static_cast<float>(std::sin(phi));
      const osg::Vec3 normal(n.y() * c, n.x(), n.y() * s);
      vertices_.push_back({a.y() * c, a.x(), a.y() * s});
      vertices_.push_back({b.y() * c, b.x(), b.y() * s});
      normals_.insert(normals_.end(), {normal, normal});
    }
    for (GLuint k = 0; k < static_cast<GLuint>(segments); ++k) {
      const GLuint a0 = first + 2 * k, b0 = a0 + 1, a1 = a0 + 2, b1 = a0 + 3;
      indices_.insert(indices_.end(), {a0, b0, b1, a0, b1, a1});
    }
  }
}

void Mesh::placedBox(const osg::Vec3& h, const osg::Matrix& m) {
  auto p = [&](float x, float y, float z) {
    return osg::Vec3(x * h.x(), y * h.y(), z * h.z()) * m;
  };
  auto n = [&](float x, float y, float z) { return turned({x, y, z}, m); };
  quad(p(1, -1, -1), p(1, 1, -1), p(1, 1, 1), p(1, -1, 1), n(1, 0, 0));
  quad(p(-1, 1, -1), p(-1, -1, -1), p(-1, -1, 1), p(-1, 1, 1), n(-1, 0, 0));
  quad(p(1, 1, -1), p(-1, 1, -1), p(-1, 1, 1), p(1, 1, 1), n(0, 1, 0));
  quad(p(-1, -1, -1), p(1, -1, -1), p(1, -1, 1), p(-1, -1, 1), n(0, -1, 0));
  quad(p(-1, -1, 1), p(1, -1, 1), p(1, 1, 1), p(-1, 1, 1), n(0, 0, 1));
  quad(p(-1, 1, -1), p(1, 1, -1), p(1, -1, -1), p(-1, -1, -1), n(0, 0, -1));
}

void Mesh::box(const osg::Vec3& centre, const osg::Vec3& halfExtents) {
  placedBox(halfExtents, osg::Matrix::translate(centre));
}

void Mesh::beam(const osg::Vec3& from, const osg::Vec3& to, float across, float up,
                const osg::Vec3& sideAxis) {
  osg::Vec3 run = to - from;
  const float length = run.normalize();
  osg::Vec3 upAxis = run ^ sideAxis;
  upAxis.normalize();
  osg::Vec3 side = upAxis ^ run;
  side.normalize();
  // Rows are the images of the box's axes (osg multiplies row vectors): x runs along the beam,
  // y across it, z = x ^ y.
  const osg::Vec3 c = (from + to) / 2;
  const osg::Matrix placement(run.x(), run.y(), run.z(), 0, side.x(), side.y(), side.z(), 0,
                              upAxis.x(), upAxis.y(), upAxis.z(), 0, c.x(), c.y(), c.z(), 1);
  placedBox({length / 2, across / 2, up / 2}, placement);
}

void Mesh::rod(const osg::Vec3& from, const osg::Vec3& to, float r, int segments) {
  osg::Vec3 axis = to - from;
  const float length = axis.normalize();
  const osg::Matrix m = alongAxis(axis, from);
  const osg::Vec3 up = turned({0, 0, 1}, m), down = -up;
  for (int k = 0; k < segments; ++k) {
    const double p0 = 2 * std::numbers::pi * k / segments;
    const double p1 = 2 * std::numbers::pi * (k + 1) / segments;
    const auto c0 = static_cast<float>(std::cos(p0)), s0 = static_cast<float>(std::sin(p0));
    const auto c1 = static_cast<float>(std::cos(p1)), s1 = static_cast<float>(std::sin(p1));
    const osg::Vec3 b0 = osg::Vec3(r * c0, r * s0, 0) * m, b1 = osg::Vec3(r * c1, r * s1, 0) * m;
    const osg::Vec3 t0 = osg::Vec3(r * c0, r * s0, length) * m;
    const osg::Vec3 t1 = osg::Vec3(r * c1, r * s1, length) * m;
    const osg::Vec3 n0 = turned({c0, s0, 0}, m), n1 = turned({c1, s1, 0}, m);
    triangle(b0, b1, t1, n0, n1, n1);
    triangle(b0, t1, t0, n0, n1, n0);
    triangle(osg::Vec3(0, 0, length) * m, t0, t1, up, up, up);
    triangle(from, b1, b0, down, down, down);
  }
}

void Mesh::cone(const osg::Vec3& base, const osg::Vec3& tip, float r, int segments) {
  osg::Vec3 axis = tip - base;
  const float h = axis.normalize();
  const osg::Matrix m = alongAxis(axis, base);
  const osg::Vec3 down = turned({0, 0, -1}, m);
  const float slope = r / h;
  for (int k = 0; k < segments; ++k) {
    const double p0 = 2 * std::numbers::pi * k / segments;
    const double p1 = 2 * std::numbers::pi * (k + 1) / segments;
    const auto c0 = static_cast<float>(std::cos(p0)), s0 = static_cast<float>(std::sin(p0));
    const auto c1 = static_cast<float>(std::cos(p1)), s1 = static_cast<float>(std::sin(p1));
    const osg::Vec3 b0 = osg::Vec3(r * c0, r * s0, 0) * m, b1 = osg::Vec3(r * c1, r * s1, 0) * m;
    const osg::Vec3 n0 = turned({c0, s0, slope}, m), n1 = turned({c1, s1, slope}, m);
    const osg::Vec3 nt = turned({(c0 + c1) / 2, (s0 + s1) / 2, slope}, m);
    triangle(b0, b1, tip, n0, n1, nt);
    triangle(base, b1, b0, down, down, down);
  }
}

osg::ref_ptr<osg::Geometry> Mesh::geometry() const {
  osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
  g->setVertexArray(new osg::Vec3Array(vertices_.begin(), vertices_.end()));
  g->setNormalArray(new osg::Vec3Array(normals_.begin(), normals_.end()),
                    osg::Array::BIND_PER_VERTEX);
  g->addPrimitiveSet(new osg::DrawElementsUInt(GL_TRIANGLES, indices_.begin(), indices_.end()));
  g->setUseDisplayList(false);
  g->setUseVertexBufferObjects(true);
  return g;
}

osg::ref_ptr<osg::Geode> geode(const Mesh& mesh) {
  osg::ref_ptr<osg::Geode> g = new osg::Geode;
  g->addDrawable(mesh.geometry());
  return g;
}

osg::ref_ptr<osg::Geode> floorGrid(float halfX, float halfY, float z, float minor, int majorEvery) {
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  for (int weight = 0; weight < 2; ++weight) {
    osg::ref_ptr<osg::Geometry> lines = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    const int nx = static_cast<int>(std::floor(halfX / minor));
    const int ny = static_cast<int>(std::floor(halfY / minor));
    for (int i = -nx; i <= nx; ++i) {
      if ((i % majorEvery == 0) != (weight == 1)) continue;
      v->push_back({i * minor, -halfY, z});
      v->push_back({i * minor, halfY, z});
    }
    for (int j = -ny; j <= ny; ++j) {
      if ((j % majorEvery == 0) != (weight == 1)) continue;
      v->push_back({-halfX, j * minor, z});
      v->push_back({halfX, j * minor, z});
    }
    lines->setVertexArray(v);
    osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
    c->push_back(weight == 1 ? osg::Vec4(0.45f, 0.47f, 0.52f, 1)
                             : osg::Vec4(0.68f, 0.70f, 0.74f, 1));
    lines->setColorArray(c, osg::Array::BIND_OVERALL);
    lines->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, static_cast<GLsizei>(v->size())));
    lines->getOrCreateStateSet()->setAttributeAndModes(
        new osg::LineWidth(weight == 1 ? 2.0f : 1.0f));
    geode->addDrawable(lines);
  }
  geode->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  return geode;
}

osg::ref_ptr<osg::Material> material(const osg::Vec4& diffuse, float shininess, float specular) {
  osg::ref_ptr<osg::Material> m = new osg::Material;
  const osg::Vec4 ambient(diffuse.r() * 0.45f, diffuse.g() * 0.45f, diffuse.b() * 0.45f, 1);
  m->setDiffuse(osg::Material::FRONT_AND_BACK, diffuse);
  m->setAmbient(osg::Material::FRONT_AND_BACK, ambient);
  m->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(specular, specular, specular, 1));
  m->setShininess(osg::Material::FRONT_AND_BACK, shininess);
  return m;
}

}  // namespace rrw::ui::shapes
