// Geometry primitives for the truck scene: surfaces of revolution for wheels and rollers, boxes
// and cylinders placed by their end points, arrows, the floor grid, and materials. Part of the
// scene builder, so it may speak OSG.
//
// Shapes accumulate into a Mesh that becomes one indexed triangle list: one draw call per body and
// material. Mesa's software renderer pays per draw call, and a body made of a hundred small
// drawables costs more than its pixels.
#pragma once

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Material>
#include <osg/Matrix>
#include <osg/Vec2>
#include <osg/Vec3>
#include <osg/Vec4>
#include <osg/ref_ptr>
#include <span>
#include <vector>

namespace rrw::ui::shapes {

class Mesh {
 public:
  // A closed lathe profile: points (axial position, radius) revolved about the local y axis.
  // Walk it with the solid on the right-hand side (left face upwards, outer surface in +y, right
  // face downwards) so that every normal points out of the material.
  void lathe(std::span<const osg::Vec2> profile, int segments);
  // An axis-aligned box from its centre and half extents.
  void box(const osg::Vec3& centre, const osg::Vec3& halfExtents);
  // A box of the given cross-section (across, up) running straight from `from` to `to`;
  // `across` is measured along `sideAxis` (which must not be parallel to the run).
  void beam(const osg::Vec3& from, const osg::Vec3& to, float across, float up,
            const osg::Vec3& sideAxis);
  // A closed cylinder of radius r from `from` to `to`.
  void rod(const osg::Vec3& from, const osg::Vec3& to, float r, int segments = 24);
  // A closed cone with its base at `base` and its tip at `tip`.
  void cone(const osg::Vec3& base, const osg::Vec3& tip, float r, int segments = 24);

  bool empty() const { return vertices_.empty(); }
  osg::ref_ptr<osg::Geometry> geometry() const;

 private:
  // A box of unit half extents scaled, then placed by `placement` (rotation and translation).
  void placedBox(const osg::Vec3& halfExtents, const osg::Matrix& placement);
  void triangle(const osg::Vec3& a, const osg::Vec3& b, const osg::Vec3& c, const osg::Vec3& na,
                const osg::Vec3& nb, const osg::Vec3& nc);
  void quad(const osg::Vec3& a, const osg::Vec3& b, const osg::Vec3& c, const osg::Vec3& d,
            const osg::Vec3& n);

  std::vector<osg::Vec3> vertices_, normals_;
  std::vector<GLuint> indices_;
};

// A geode holding one mesh.
osg::ref_ptr<osg::Geode> geode(const Mesh& mesh);

// Lines every `minor` metres over a rectangle of half-sizes halfX, halfY at height z, with every
// `majorEvery`-th line heavier.
osg::ref_ptr<osg::Geode> floorGrid(float halfX, float halfY, float z, float minor, int majorEvery);

// A lit material: diffuse colour, with an ambient share and an optional metallic highlight.
osg::ref_ptr<osg::Material> material(const osg::Vec4& diffuse, float shininess, float specular);

}  // namespace rrw::ui::shapes
