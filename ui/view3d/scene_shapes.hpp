// Geometry primitives for the truck scene: surfaces of revolution for wheels and rollers, boxes
// and cylinders placed by their end points, arrows, the floor grid, and materials. Part of the
// scene builder, so it may speak OSG.
#pragma once

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Material>
#include <osg/Vec2>
#include <osg/Vec3>
#include <osg/Vec4>
#include <osg/ref_ptr>
#include <span>

namespace rrw::ui::shapes {

// A closed lathe profile: points (axial position, radius) revolved about the local y axis.
// Walk it with the solid on the right-hand side (left face upwards, outer surface in +y, right
// face downwards) so that every normal points out of the material.
osg::ref_ptr<osg::Geometry> lathe(std::span<const osg::Vec2> profile, int segments);

// An axis-aligned box from its centre and half extents.
osg::ref_ptr<osg::Drawable> box(const osg::Vec3& centre, const osg::Vec3& halfExtents);

// A box of the given cross-section (across, up) running straight from `from` to `to`; `across`
// is measured along `sideAxis` (which must not be parallel to the run).
osg::ref_ptr<osg::Drawable> beam(const osg::Vec3& from, const osg::Vec3& to, float across,
                                 float up, const osg::Vec3& sideAxis);

// A cylinder of radius r from `from` to `to`.
osg::ref_ptr<osg::Drawable> rod(const osg::Vec3& from, const osg::Vec3& to, float r);

// An arrow of unit length along +y from the origin: a shaft and a head, `radius` the shaft's.
osg::ref_ptr<osg::Geode> unitArrowShaft(float radius);
osg::ref_ptr<osg::Geode> arrowHead(float radius, float length);

// Lines every `minor` metres over a square of half-size `halfSize` at height z, in two weights.
osg::ref_ptr<osg::Geode> floorGrid(float halfX, float halfY, float z, float minor, int majorEvery);

// A lit material: diffuse colour, with an ambient share and an optional metallic highlight.
osg::ref_ptr<osg::Material> material(const osg::Vec4& diffuse, float shininess, float specular);

}  // namespace rrw::ui::shapes
