#include "scene_shapes.hpp"

#include <cmath>
#include <numbers>
#include <osg/LineWidth>
#include <osg/Shape>
#include <osg/ShapeDrawable>

namespace rrw::ui::shapes {

osg::ref_ptr<osg::Geometry> lathe(std::span<const osg::Vec2> profile, int segments) {
  osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
  osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
  // Each profile edge is its own strip with its own normal, so the corners of a wheel's rim and
  // flange stay sharp while the surface is smooth around the axis.
  for (std::size_t i = 0; i + 1 < profile.size(); ++i) {
    const osg::Vec2 a = profile[i], b = profile[i + 1];
    const osg::Vec2 t = b - a;
    if (t.length2() == 0) continue;
    osg::Vec2 n(-t.y(), t.x());  // (axial, radial) normal, the solid on the right
    n.normalize();
    const auto first = static_cast<GLint>(vertices->size());
    for (int k = 0; k <= segments; ++k) {
      const double phi = 2 * std::numbers::pi * k / segments;
      const auto c = static_cast<float>(std::cos(phi)), s = static_cast<float>(std::sin(phi));
      vertices->push_back({a.y() * c, a.x(), a.y() * s});
      vertices->push_back({b.y() * c, b.x(), b.y() * s});
      normals->push_back({n.y() * c, n.x(), n.y() * s});
      normals->push_back({n.y() * c, n.x(), n.y() * s});
    }
    g->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLE_STRIP, first, 2 * (segments + 1)));
  }
  g->setVertexArray(vertices);
  g->setNormalArray(normals, osg::Array::BIND_PER_VERTEX);
  return g;
}

osg::ref_ptr<osg::Drawable> box(const osg::Vec3& centre, const osg::Vec3& halfExtents) {
  return new osg::ShapeDrawable(new osg::Box(centre, 2 * halfExtents.x(), 2 * halfExtents.y(),
                                             2 * halfExtents.z()));
}

osg::ref_ptr<osg::Drawable> beam(const osg::Vec3& from, const osg::Vec3& to, float across,
                                 float up, const osg::Vec3& sideAxis) {
  osg::Vec3 run = to - from;
  const float length = run.normalize();
  osg::Vec3 upAxis = run ^ sideAxis;
  upAxis.normalize();
  osg::Vec3 side = upAxis ^ run;
  side.normalize();
  // Rows are the images of the box's axes (osg multiplies row vectors): x runs along the beam,
  // y across it, z = x ^ y.
  const osg::Matrix basis(run.x(), run.y(), run.z(), 0, side.x(), side.y(), side.z(), 0,
                          upAxis.x(), upAxis.y(), upAxis.z(), 0, 0, 0, 0, 1);
  osg::ref_ptr<osg::Box> b = new osg::Box((from + to) / 2, length, across, up);
  b->setRotation(basis.getRotate());
  return new osg::ShapeDrawable(b);
}

osg::ref_ptr<osg::Drawable> rod(const osg::Vec3& from, const osg::Vec3& to, float r) {
  osg::Vec3 axis = to - from;
  const float length = axis.normalize();
  osg::ref_ptr<osg::Cylinder> c = new osg::Cylinder((from + to) / 2, r, length);
  osg::Quat q;
  q.makeRotate(osg::Vec3(0, 0, 1), axis);
  c->setRotation(q);
  return new osg::ShapeDrawable(c);
}

osg::ref_ptr<osg::Geode> unitArrowShaft(float radius) {
  osg::ref_ptr<osg::Geode> g = new osg::Geode;
  g->addDrawable(rod({0, 0, 0}, {0, 1, 0}, radius));
  return g;
}

osg::ref_ptr<osg::Geode> arrowHead(float radius, float length) {
  // osg::Cone puts its base a quarter of the height below the centre.
  osg::ref_ptr<osg::Cone> cone = new osg::Cone(osg::Vec3(0, 0, 0.25f * length), radius, length);
  osg::Quat q;
  q.makeRotate(osg::Vec3(0, 0, 1), osg::Vec3(0, 1, 0));
  cone->setCenter(q * cone->getCenter());
  cone->setRotation(q);
  osg::ref_ptr<osg::Geode> g = new osg::Geode;
  g->addDrawable(new osg::ShapeDrawable(cone));
  return g;
}

osg::ref_ptr<osg::Geode> floorGrid(float halfX, float halfY, float z, float minor,
                                   int majorEvery) {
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
    c->push_back(weight == 1 ? osg::Vec4(0.45f, 0.47f, 0.52f, 1) : osg::Vec4(0.68f, 0.70f, 0.74f, 1));
    lines->setColorArray(c, osg::Array::BIND_OVERALL);
    lines->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, static_cast<GLsizei>(v->size())));
    lines->getOrCreateStateSet()->setAttributeAndModes(new osg::LineWidth(weight == 1 ? 2.0f : 1.0f));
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
