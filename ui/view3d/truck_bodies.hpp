// Geometry of each body of the truck and the rig, in the body's own frame (the frame the poses
// of truck_kinematics place): x along the rig, y lateral, z up, origin at the body's reference
// point. Dimensions come from the parameter set where the model has them (gauge, wheelbase,
// sideframe separation, wheel and roller radii, crown radius, conicity); the rest are the 1/5
// scale of a standard freight truck (AAR wheel rim and flange, 132 RE rail head).
#pragma once

#include <osg/Geode>
#include <osg/Group>
#include <osg/Material>
#include <osg/Vec4>
#include <osg/ref_ptr>

#include "rrw/parameters.hpp"

namespace rrw::ui::bodies {

// Colours chosen to differ in hue and in lightness, so the bodies stay apart on screen and on a
// greyscale print: light steel rollers, dark blue wheels, orange-red sideframes, yellow bolster,
// green bar.
struct Palette {
  osg::Vec4 roller, shaft, wheel, axle, sideframe, bolster, bar, stand, marks, contact, force,
      table, spring;
};
const Palette& palette();

osg::ref_ptr<osg::StateSet> materialState(const osg::Vec4& colour, float shininess, float specular);

// Wheelset frame: origin at the axle centre. One wheel (side +1 or -1), coned tread with the
// flange inboard; the axle; white marks on the outer faces that make the rotation visible.
osg::ref_ptr<osg::Geode> wheel(const Parameters& p, int side);
osg::ref_ptr<osg::Geode> axle(const Parameters& p);
osg::ref_ptr<osg::Geode> wheelMarks(const Parameters& p);

// Rollerset frame: origin on the shaft axis, midway between the rollers. A roller (crowned head
// like the rail it models), the shaft, marks on the rollers' outer faces.
osg::ref_ptr<osg::Geode> roller(const Parameters& p, int side);
osg::ref_ptr<osg::Geode> rollerShaft(const Parameters& p);
osg::ref_ptr<osg::Geode> rollerMarks(const Parameters& p);

// Sideframe frame: origin at the sideframe centre, axle height. Pedestals with bearing housings
// at +-l1, compression and tension members, the columns of the bolster opening, and the
// spring nest the bolster end rests on.
osg::ref_ptr<osg::Group> sideframe(const Parameters& p);

// Bolster frame: origin at the truck centre, axle height. The bolster beam across both
// sideframes and the lug the restraining bar is pinned to.
osg::ref_ptr<osg::Group> bolster(const Parameters& p);

// Height of the restraining bar's axis above the axles.
double barHeightAboveAxle();
// Bar frame: origin at its midpoint, axis along x, length kRestrainingBarLength.
osg::ref_ptr<osg::Geode> restrainingBar();

// Fixed rig, in the rig frame: the table with its grid, the roller bearing blocks, the stand post
// the restraining bar is pinned to, and an arrow marking the direction of travel.
osg::ref_ptr<osg::Group> rig(const Parameters& p);
double tableHeight(const Parameters& p);

}  // namespace rrw::ui::bodies
