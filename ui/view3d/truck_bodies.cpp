#include "view3d/truck_bodies.hpp"

#include <cmath>
#include <numbers>
#include <osg/Geometry>
#include <osg/StateSet>
#include <osgText/Text>
#include <span>
#include <vector>

#include "rrw/truck_kinematics.hpp"
#include "view3d/scene_shapes.hpp"

namespace rrw::ui::bodies {
namespace {

using osg::Vec2;
using osg::Vec3;

// 1/5 of the AAR wheel: 5 11/16-in rim, tape line 2 3/4 in from the back of the flange, 1-in
// flange; axle 1/5 of a 6 1/2-in wheel seat, enlarged a little so it reads at a distance.
constexpr float kRimBack = -0.0140f;  // back of the rim (flange side), from the tape line
constexpr float kRimFront = 0.0144f;  // front face of the rim
constexpr float kFlangeHeight = 0.0058f;
constexpr float kRimInner = 0.068f;  // radius where the rim meets the web
constexpr float kAxleRadius = 0.012f;
// 1/5 of a 132 RE head (3 in wide, 1.7 in deep) on a roller disc.
constexpr float kHeadHalfWidth = 0.0078f;
constexpr float kHeadDepth = 0.0090f;
constexpr float kRollerDiscHalf = 0.018f;
constexpr float kShaftRadius = 0.020f;
constexpr float kSideframeWidth = 0.022f;
constexpr float kBarHeight = 0.050f;
// Facets around the axis: enough that a 330-mm roller's outline reads round at full screen,
// few enough that Mesa's software renderer keeps up (vertices are lit per vertex).
constexpr int kSegments = 56;

float f(double v) { return static_cast<float>(v); }

// A profile built for the +y side, mirrored for the -y side (reversed to keep normals outward).
std::vector<Vec2> sided(std::vector<Vec2> profile, int side) {
  if (side > 0) return profile;
  std::vector<Vec2> out(profile.rbegin(), profile.rend());
  for (Vec2& v : out) v.x() = -v.x();
  return out;
}

osg::ref_ptr<osg::Geode> geodeOf(const shapes::Mesh& mesh, const osg::ref_ptr<osg::StateSet>& s) {
  osg::ref_ptr<osg::Geode> g = shapes::geode(mesh);
  g->setStateSet(s);
  return g;
}

shapes::Mesh latheMesh(std::span<const Vec2> profile, int segments) {
  shapes::Mesh m;
  m.lathe(profile, segments);
  return m;
}

shapes::Mesh rodMesh(const Vec3& from, const Vec3& to, float r) {
  shapes::Mesh m;
  m.rod(from, to, r);
  return m;
}

}  // namespace

const Palette& palette() {
  static const Palette p{
      .roller = {0.80f, 0.81f, 0.84f, 1},
      .shaft = {0.42f, 0.43f, 0.46f, 1},
      .wheel = {0.13f, 0.24f, 0.52f, 1},
      .axle = {0.50f, 0.52f, 0.56f, 1},
      .sideframe = {0.86f, 0.32f, 0.10f, 1},
      .bolster = {0.96f, 0.78f, 0.10f, 1},
      .bar = {0.10f, 0.58f, 0.30f, 1},
      .stand = {0.40f, 0.43f, 0.48f, 1},
      .marks = {0.97f, 0.97f, 0.97f, 1},
      .contact = {0.93f, 0.10f, 0.75f, 1},
      .force = {0.05f, 0.70f, 0.85f, 1},
      .table = {0.93f, 0.93f, 0.91f, 1},
      .spring = {0.22f, 0.22f, 0.24f, 1},
  };
  return p;
}

osg::ref_ptr<osg::StateSet> materialState(const osg::Vec4& colour, float shininess,
                                          float specular) {
  osg::ref_ptr<osg::StateSet> s = new osg::StateSet;
  s->setAttributeAndModes(shapes::material(colour, shininess, specular));
  return s;
}

osg::ref_ptr<osg::Geode> wheel(const Parameters& p, int side) {
  const float a = f(p.half_gauge), R = f(p.wheel_radius), lam = f(p.conicity);
  // u is measured outwards from the tape line (the nominal contact at y = +-a).
  const std::vector<Vec2> u_r = {
      {-0.016f, kAxleRadius},
      {-0.016f, 0.026f},
      {-0.007f, 0.028f},
      {-0.006f, kRimInner - 0.002f},
      {kRimBack, kRimInner},
      {kRimBack, R + kFlangeHeight - 0.0022f},
      {-0.0128f, R + kFlangeHeight},
      {-0.0108f, R + kFlangeHeight},
      {-0.0086f, R + 0.0032f},
      {-0.0068f, R + 0.0009f},
      {-0.0050f, R + lam * 0.0050f},
      {0.0125f, R - lam * 0.0125f},
      {kRimFront, R - lam * 0.0125f - 0.0016f},
      {kRimFront, kRimInner},
      {0.006f, kRimInner - 0.002f},
      {0.007f, 0.028f},
      {0.014f, 0.026f},
      {0.014f, kAxleRadius},
  };
  std::vector<Vec2> profile;
  for (const Vec2& v : u_r) profile.push_back({a + v.x(), v.y()});
  const auto& pal = palette();
  return geodeOf(latheMesh(sided(profile, side), kSegments), materialState(pal.wheel, 40, 0.5f));
}

osg::ref_ptr<osg::Geode> axle(const Parameters& p) {
  const float a = f(p.half_gauge);
  return geodeOf(rodMesh({0, -a - 0.022f, 0}, {0, a + 0.022f, 0}, kAxleRadius),
                 materialState(palette().axle, 60, 0.6f));
}

osg::ref_ptr<osg::Geode> wheelMarks(const Parameters& p) {
  const float a = f(p.half_gauge), R = f(p.wheel_radius);
  shapes::Mesh gMesh;
  for (int side : {1, -1}) {
    const float y = side * (a + kRimFront + 0.0008f);
    gMesh.box({0, y, (0.030f + R - 0.004f) / 2}, {0.0032f, 0.0008f, (R - 0.004f - 0.030f) / 2});
  }
  return geodeOf(gMesh, materialState(palette().marks, 10, 0.1f));
}

osg::ref_ptr<osg::Geode> roller(const Parameters& p, int side) {
  const float a = f(p.half_gauge), R = f(p.roller_radius), Rc = f(p.rail_crown_radius);
  const float crownHalf = kHeadHalfWidth - 0.0016f;  // the rest is the rounded gauge corner
  auto crown = [&](float u) { return R - (Rc - std::sqrt(Rc * Rc - u * u)); };
  std::vector<Vec2> u_r = {
      {-0.030f, kShaftRadius},           {-0.030f, 0.046f},
      {-kRollerDiscHalf, 0.052f},        {-kRollerDiscHalf, R - kHeadDepth},
      {-kHeadHalfWidth, R - kHeadDepth}, {-kHeadHalfWidth, crown(crownHalf) - 0.0016f},
  };
  for (int k = 0; k <= 6; ++k) {
    const float u = -crownHalf + 2 * crownHalf * static_cast<float>(k) / 6;
    u_r.push_back({u, crown(u)});
  }
  for (const Vec2& v : std::vector<Vec2>{{kHeadHalfWidth, crown(crownHalf) - 0.0016f},
                                         {kHeadHalfWidth, R - kHeadDepth},
                                         {kRollerDiscHalf, R - kHeadDepth},
                                         {kRollerDiscHalf, 0.052f},
                                         {0.030f, 0.046f},
                                         {0.030f, kShaftRadius}})
    u_r.push_back(v);
  std::vector<Vec2> profile;
  for (const Vec2& v : u_r) profile.push_back({a + v.x(), v.y()});
  return geodeOf(latheMesh(sided(profile, side), 80), materialState(palette().roller, 90, 0.8f));
}

osg::ref_ptr<osg::Geode> rollerShaft(const Parameters& p) {
  const float a = f(p.half_gauge);
  return geodeOf(rodMesh({0, -a - 0.13f, 0}, {0, a + 0.13f, 0}, kShaftRadius),
                 materialState(palette().shaft, 60, 0.6f));
}

osg::ref_ptr<osg::Geode> rollerMarks(const Parameters& p) {
  const float a = f(p.half_gauge), R = f(p.roller_radius);
  shapes::Mesh gMesh;
  const float r0 = 0.055f, r1 = R - kHeadDepth - 0.004f;
  for (int side : {1, -1}) {
    const float y = side * (a + kRollerDiscHalf + 0.0008f);
    gMesh.box({0, y, (r0 + r1) / 2}, {0.005f, 0.0008f, (r1 - r0) / 2});
  }
  return geodeOf(gMesh, materialState(palette().marks, 10, 0.1f));
}

osg::ref_ptr<osg::Group> sideframe(const Parameters& p) {
  const float L = f(p.half_wheelbase), w = kSideframeWidth;
  const Vec3 across(0, 1, 0);
  shapes::Mesh frameMesh;
  for (float s : {1.0f, -1.0f}) {
    frameMesh.box({s * L, 0, 0.006f}, {0.028f, w / 2, 0.030f});  // pedestal
    frameMesh.rod({s * L, -0.017f, 0}, {s * L, 0.017f, 0}, 0.021f);
    // tension member, from the pedestal down to under the bolster opening
    frameMesh.beam({s * (L - 0.022f), 0, -0.016f}, {s * 0.056f, 0, -0.080f}, w, 0.018f, across);
    // column of the bolster opening
    frameMesh.beam({s * 0.050f, 0, -0.090f}, {s * 0.050f, 0, 0.052f}, w, 0.014f, across);
    // diagonal strut between pedestal top and column foot
    frameMesh.beam({s * (L - 0.030f), 0, 0.034f}, {s * 0.058f, 0, -0.050f}, w * 0.8f, 0.010f,
                   across);
  }
  // Compression member along the top, and the bottom of the spring seat.
  frameMesh.beam({-L - 0.028f, 0, 0.044f}, {L + 0.028f, 0, 0.044f}, w, 0.018f, across);
  frameMesh.beam({-0.058f, 0, -0.080f}, {0.058f, 0, -0.080f}, w, 0.020f, across);
  osg::ref_ptr<osg::Geode> frame = shapes::geode(frameMesh);
  frame->setStateSet(materialState(palette().sideframe, 25, 0.25f));

  shapes::Mesh springsMesh;
  for (float x : {-0.020f, 0.0f, 0.020f})
    springsMesh.rod({x, 0, -0.070f}, {x, 0, -0.032f}, 0.0085f);
  osg::ref_ptr<osg::Geode> springs = shapes::geode(springsMesh);
  springs->setStateSet(materialState(palette().spring, 30, 0.3f));

  osg::ref_ptr<osg::Group> g = new osg::Group;
  g->addChild(frame);
  g->addChild(springs);
  return g;
}

osg::ref_ptr<osg::Group> bolster(const Parameters& p) {
  const float d = f(p.half_sideframe_separation);
  shapes::Mesh beamMesh;
  beamMesh.box({0, 0, -0.005f}, {0.030f, d + 0.030f, 0.027f});
  // The bolster deepens in the middle, like the fish-belly of a full-size one.
  beamMesh.beam({0, -d + 0.02f, -0.032f}, {0, 0, -0.048f}, 0.060f, 0.014f, Vec3(1, 0, 0));
  beamMesh.beam({0, 0, -0.048f}, {0, d - 0.02f, -0.032f}, 0.060f, 0.014f, Vec3(1, 0, 0));
  beamMesh.rod({0, 0, 0.022f}, {0, 0, 0.030f}, 0.024f);  // centre plate
  osg::ref_ptr<osg::Geode> beam = shapes::geode(beamMesh);
  beam->setStateSet(materialState(palette().bolster, 25, 0.25f));

  shapes::Mesh lugMesh;
  lugMesh.box({0, 0, (0.030f + kBarHeight) / 2},
              {0.010f, 0.012f, (kBarHeight - 0.030f) / 2 + 0.008f});
  osg::ref_ptr<osg::Geode> lug = shapes::geode(lugMesh);
  lug->setStateSet(materialState(palette().stand, 30, 0.3f));

  osg::ref_ptr<osg::Group> g = new osg::Group;
  g->addChild(beam);
  g->addChild(lug);
  return g;
}

double barHeightAboveAxle() { return static_cast<double>(kBarHeight); }

osg::ref_ptr<osg::Geode> restrainingBar() {
  const float half = f(kRestrainingBarLength / 2);
  shapes::Mesh gMesh;
  gMesh.rod({-half + 0.012f, 0, 0}, {half - 0.012f, 0, 0}, 0.0065f);
  for (float s : {-1.0f, 1.0f})  // rod ends (clevises) at the stand pin and the bolster lug
    gMesh.box({s * (half - 0.012f), 0, 0}, {0.014f, 0.011f, 0.011f});
  return geodeOf(gMesh, materialState(palette().bar, 30, 0.3f));
}

double tableHeight(const Parameters& p) { return -p.roller_radius - 0.050; }

osg::ref_ptr<osg::Group> rig(const Parameters& p) {
  const float a = f(p.half_gauge), table = f(tableHeight(p));
  const float barZ = f(axleHeight(p) + static_cast<double>(kBarHeight));
  const float barX = f(-kRestrainingBarLength);
  const float halfX = 1.1f, halfY = 0.55f;
  osg::ref_ptr<osg::Group> g = new osg::Group;

  shapes::Mesh topMesh;
  topMesh.box({0, 0, table - 0.015f}, {halfX, halfY, 0.015f});
  osg::ref_ptr<osg::Geode> top = shapes::geode(topMesh);
  top->setStateSet(materialState(palette().table, 5, 0.05f));
  g->addChild(top);
  g->addChild(shapes::floorGrid(halfX, halfY, table + 0.0006f, 0.05f, 10));

  shapes::Mesh steelMesh;
  for (double x : rollerShaftPositions(p)) {
    for (float s : {1.0f, -1.0f}) {
      const float y = s * (a + 0.090f);
      steelMesh.box({f(x), y, (table + 0.032f) / 2}, {0.032f, 0.020f, (0.032f - table) / 2});
    }
  }
  // The stand post the restraining bar is pinned to, beyond the trailing rollerset.
  steelMesh.box({barX, 0, (table + barZ) / 2}, {0.020f, 0.020f, (barZ - table) / 2});
  steelMesh.box({barX, 0, table + 0.006f}, {0.070f, 0.070f, 0.006f});
  osg::ref_ptr<osg::Geode> steel = shapes::geode(steelMesh);
  steel->setStateSet(materialState(palette().stand, 30, 0.3f));
  g->addChild(steel);

  // Direction of travel: the truck runs towards +x while the roller tops move towards -x.
  osg::ref_ptr<osg::Geometry> arrow = new osg::Geometry;
  // On the table ahead of the leading rollerset, along the centreline.
  const float x0 = f(p.half_wheelbase + p.roller_radius) + 0.07f, z = table + 0.0012f;
  const float x1 = x0 + 0.17f, x2 = x1 + 0.06f, w = 0.009f;
  osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
  for (const Vec3& q :
       {Vec3(x0, -w, z), Vec3(x1, -w, z), Vec3(x1, w, z), Vec3(x0, -w, z), Vec3(x1, w, z),
        Vec3(x0, w, z), Vec3(x1, -2.8f * w, z), Vec3(x2, 0, z), Vec3(x1, 2.8f * w, z)})
    v->push_back(q);
  arrow->setVertexArray(v);
  osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
  c->push_back(palette().stand);
  arrow->setColorArray(c, osg::Array::BIND_OVERALL);
  arrow->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 9));
  osg::ref_ptr<osgText::Text> label = new osgText::Text;
  label->setFont("DejaVuSans.ttf");
  label->setFontResolution(64, 64);
  label->setCharacterSize(0.028f);
  label->setAxisAlignment(osgText::Text::XY_PLANE);
  label->setAlignment(osgText::Text::CENTER_TOP);
  label->setPosition({(x0 + x2) / 2, -0.04f, z});
  label->setColor(palette().stand);
  label->setText("direction of travel");
  osg::ref_ptr<osg::Geode> marking = new osg::Geode;
  marking->addDrawable(arrow);
  marking->addDrawable(label);
  marking->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  // Flat marks on the table, not closed bodies: drawn whichever way they face.
  marking->getOrCreateStateSet()->setMode(GL_CULL_FACE, osg::StateAttribute::OFF);
  g->addChild(marking);
  return g;
}

}  // namespace rrw::ui::bodies
