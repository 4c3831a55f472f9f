#include "view3d/truck_scene.hpp"

#include <cmath>
#include <numbers>
#include <osg/Group>
#include <osg/Light>
#include <osg/LightModel>
#include <osg/LightSource>
#include <osg/MatrixTransform>

#include "view3d/scene_shapes.hpp"
#include "view3d/truck_bodies.hpp"
#include "view3d/truck_hud.hpp"

namespace rrw::ui {
namespace {

using osg::Matrix;
using osg::MatrixTransform;
using osg::ref_ptr;

constexpr float kArrowRadius = 0.0035f;
constexpr double kArrowHead = 0.022;

Matrix poseMatrix(const BodyPose& b) {
  return Matrix::rotate(b.yaw, osg::Z_AXIS) * Matrix::translate(b.x, b.y, b.z);
}

ref_ptr<osg::LightSource> directionalLight(int number, const osg::Vec3& towards, float diffuse,
                                           float ambient, float specular) {
  ref_ptr<osg::Light> l = new osg::Light(static_cast<unsigned>(number));
  osg::Vec3 dir = towards;
  dir.normalize();
  l->setPosition(osg::Vec4(dir, 0));
  l->setDiffuse({diffuse, diffuse, diffuse, 1});
  l->setAmbient({ambient, ambient, ambient, 1});
  l->setSpecular({specular, specular, specular, 1});
  ref_ptr<osg::LightSource> s = new osg::LightSource;
  s->setLight(l);
  return s;
}

// Wheel index in the thesis's numbering (0..3 for wheels 1..4).
std::size_t wheelIndex(std::size_t wheelset, int side) { return 2 * wheelset + (side > 0 ? 0 : 1); }

}  // namespace

struct TruckScene::Impl {
  struct Wheelset {
    ref_ptr<MatrixTransform> pose = new MatrixTransform, spin = new MatrixTransform;
    std::array<ref_ptr<osg::Geode>, 2> wheels;  // +y, -y
    std::array<ref_ptr<MatrixTransform>, 2> arrow, arrowShaft, arrowHead;
  };

  Parameters params;
  ref_ptr<osg::Group> root = new osg::Group;
  ref_ptr<osg::Group> world = new osg::Group;
  TruckHud hud;
  std::array<Wheelset, 2> wheelsets;
  std::array<ref_ptr<MatrixTransform>, 2> sideframes, rollerSpins;
  ref_ptr<MatrixTransform> bolster, bar;
  ref_ptr<osg::StateSet> wheelNormal, wheelContact;

  TruckPoses poses;
  PerWheelFlag contact{};
  std::optional<PerWheel> forces;
  double metresPerNewton = 1e-3;
  double wheelAngle = 0, rollerAngle = 0;

  Impl() {
    root->addChild(world);
    root->addChild(hud.camera());
    setUpLighting();
  }

  void setUpLighting() {
    // Fixed to the rig: a key light from above, in front and on the -y side (where the default
    // camera is), and a softer fill from the other side; ambient light keeps undersides readable.
    world->addChild(directionalLight(0, {0.45f, -0.55f, 1.0f}, 0.72f, 0.30f, 0.6f));
    world->addChild(directionalLight(1, {-0.6f, 0.8f, 0.35f}, 0.34f, 0.0f, 0.1f));
    osg::StateSet* s = world->getOrCreateStateSet();
    // The viewer runs without its headlight, and then leaves GL_LIGHTING to the scene.
    s->setMode(GL_LIGHTING, osg::StateAttribute::ON);
    for (int i = 0; i < 2; ++i)
      s->setMode(GL_LIGHT0 + static_cast<unsigned>(i), osg::StateAttribute::ON);
    ref_ptr<osg::LightModel> model = new osg::LightModel;
    model->setAmbientIntensity({0.24f, 0.24f, 0.26f, 1});
    model->setLocalViewer(false);
    s->setAttributeAndModes(model);
    // Every body is a closed mesh wound counter-clockwise seen from outside
    // (test_truck_scene_geometry checks it), so back faces are never seen: culling them halves
    // what Mesa's software renderer rasterises, the table's underside under its whole top
    // included.
    s->setMode(GL_CULL_FACE, osg::StateAttribute::ON);
  }

  void build() {
    world->removeChildren(2, world->getNumChildren() - 2);  // keep the two lights
    const Parameters& p = params;
    const auto& pal = bodies::palette();
    wheelNormal = bodies::materialState(pal.wheel, 40, 0.5f);
    wheelContact = bodies::materialState(pal.contact, 40, 0.5f);

    world->addChild(bodies::rig(p));
    const auto shafts = rollerShaftPositions(p);
    for (std::size_t i = 0; i < 2; ++i) {
      ref_ptr<MatrixTransform> set = new MatrixTransform(Matrix::translate(shafts[i], 0, 0));
      rollerSpins[i] = new MatrixTransform;
      rollerSpins[i]->addChild(bodies::roller(p, 1));
      rollerSpins[i]->addChild(bodies::roller(p, -1));
      rollerSpins[i]->addChild(bodies::rollerShaft(p));
      rollerSpins[i]->addChild(bodies::rollerMarks(p));
      set->addChild(rollerSpins[i]);
      world->addChild(set);
    }

    shapes::Mesh shaftMesh, headMesh;
    shaftMesh.rod({0, 0, 0}, {0, 1, 0}, kArrowRadius, 12);
    headMesh.cone({0, 0, 0}, {0, static_cast<float>(kArrowHead), 0}, 2.4f * kArrowRadius, 16);
    const ref_ptr<osg::Geode> shaft = shapes::geode(shaftMesh), head = shapes::geode(headMesh);
    for (std::size_t i = 0; i < 2; ++i) {
      Wheelset& w = wheelsets[i];
      w = Wheelset{};
      w.wheels = {bodies::wheel(p, 1), bodies::wheel(p, -1)};
      for (auto& wheel : w.wheels) w.spin->addChild(wheel);
      w.spin->addChild(bodies::axle(p));
      w.spin->addChild(bodies::wheelMarks(p));
      w.pose->addChild(w.spin);
      for (std::size_t s = 0; s < 2; ++s) {
        w.arrow[s] = new MatrixTransform;
        w.arrowShaft[s] = new MatrixTransform;
        w.arrowHead[s] = new MatrixTransform;
        w.arrowShaft[s]->addChild(shaft);
        w.arrowHead[s]->addChild(head);
        w.arrow[s]->addChild(w.arrowShaft[s]);
        w.arrow[s]->addChild(w.arrowHead[s]);
        w.arrow[s]->setStateSet(bodies::materialState(pal.force, 20, 0.2f));
        // The shaft is scaled along its length.
        w.arrow[s]->getStateSet()->setMode(GL_NORMALIZE, osg::StateAttribute::ON);
        w.pose->addChild(w.arrow[s]);
      }
      world->addChild(w.pose);
    }
    for (std::size_t i = 0; i < 2; ++i) {
      sideframes[i] = new MatrixTransform;
      sideframes[i]->addChild(bodies::sideframe(p));
      world->addChild(sideframes[i]);
    }
    bolster = new MatrixTransform;
    bolster->addChild(bodies::bolster(p));
    world->addChild(bolster);
    bar = new MatrixTransform;
    bar->addChild(bodies::restrainingBar());
    bar->getOrCreateStateSet()->setMode(GL_NORMALIZE, osg::StateAttribute::ON);
    world->addChild(bar);

    poses = truckPoses(p, State::Zero());
    contact = {};
    forces.reset();
    hud.setForceScale(std::nullopt);
    applyPoses();
    applySpin();
    applyContact();
    applyForces();
  }

  void applyPoses() {
    for (std::size_t i = 0; i < 2; ++i) {
      wheelsets[i].pose->setMatrix(poseMatrix(poses.wheelsets[i]));
      sideframes[i]->setMatrix(poseMatrix(poses.sideframes[i]));
    }
    bolster->setMatrix(poseMatrix(poses.bolster));
    BodyPose b = poses.restraining_bar.pose;
    b.z += bodies::barHeightAboveAxle();
    bar->setMatrix(Matrix::scale(poses.restraining_bar.length / kRestrainingBarLength, 1, 1) *
                   poseMatrix(b));
  }

  void applySpin() {
    for (auto& w : wheelsets) w.spin->setMatrix(Matrix::rotate(wheelAngle, osg::Y_AXIS));
    for (auto& r : rollerSpins) r->setMatrix(Matrix::rotate(rollerAngle, osg::Y_AXIS));
  }

  void applyContact() {
    for (std::size_t i = 0; i < 2; ++i)
      for (std::size_t s = 0; s < 2; ++s)
        wheelsets[i].wheels[s]->setStateSet(contact[wheelIndex(i, s == 0 ? 1 : -1)] ? wheelContact
                                                                                    : wheelNormal);
  }

  void applyForces() {
    const double a = params.half_gauge, R = params.wheel_radius;
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t s = 0; s < 2; ++s) {
        auto& arrow = wheelsets[i].arrow[s];
        const int side = s == 0 ? 1 : -1;
        const double force = forces ? (*forces)[wheelIndex(i, side)] : 0.0;
        const double length = std::abs(force) * metresPerNewton;
        if (!forces || length < 1e-4) {
          arrow->setNodeMask(0);
          continue;
        }
        arrow->setNodeMask(~0u);
        // Drawn pushing on the wheel: the tip just beside the tread at the contact, the tail
        // out on the side the force comes from, so the arrow is not hidden inside the wheel.
        const double dir = force < 0 ? -1.0 : 1.0;
        const double tipY = side * a - dir * 0.018;
        const double tailY = tipY - dir * length;
        const double turn = force < 0 ? std::numbers::pi : 0.0;
        arrow->setMatrix(Matrix::rotate(turn, osg::Z_AXIS) *
                         Matrix::translate(0, tailY, -R + 0.012));
        const double head = std::min(kArrowHead, 0.5 * length);
        wheelsets[i].arrowShaft[s]->setMatrix(Matrix::scale(1, std::max(length - head, 1e-4), 1));
        wheelsets[i].arrowHead[s]->setMatrix(
            Matrix::scale(head / kArrowHead, head / kArrowHead, head / kArrowHead) *
            Matrix::translate(0, length - head, 0));
      }
    }
  }
};

TruckScene::TruckScene(const Parameters& p) : d_(std::make_unique<Impl>()) { rebuild(p); }

TruckScene::~TruckScene() = default;

osg::Node* TruckScene::root() const { return d_->root.get(); }

void TruckScene::rebuild(const Parameters& p) {
  d_->params = p;
  d_->build();
}

const Parameters& TruckScene::parameters() const { return d_->params; }

void TruckScene::setPoses(const TruckPoses& poses) {
  d_->poses = poses;
  d_->applyPoses();
}

void TruckScene::setSpin(double wheelAngle, double rollerAngle) {
  d_->wheelAngle = wheelAngle;
  d_->rollerAngle = rollerAngle;
  d_->applySpin();
}

void TruckScene::setFlangeContact(const PerWheelFlag& contact) {
  if (contact == d_->contact) return;
  d_->contact = contact;
  d_->applyContact();
}

void TruckScene::setLateralForces(const std::optional<PerWheel>& forces, double metresPerNewton) {
  const double scale = metresPerNewton > 0 ? metresPerNewton : 1e-3;
  if (forces.has_value() != d_->forces.has_value() || scale != d_->metresPerNewton)
    d_->hud.setForceScale(forces ? std::optional<double>(scale) : std::nullopt);
  d_->forces = forces;
  d_->metresPerNewton = scale;
  d_->applyForces();
}

void TruckScene::setHudStatus(const HudStatus& status) { d_->hud.setStatus(status); }

void TruckScene::setHudVisible(bool visible) { d_->hud.camera()->setNodeMask(visible ? ~0u : 0u); }

void TruckScene::resizeHud(int width, int height, double scale) {
  d_->hud.resize(width, height, scale);
}

TruckScene::Bounds TruckScene::bounds() const { return boundsFor(d_->params); }

TruckScene::Bounds TruckScene::boundsFor(const Parameters& p) {
  return {p.half_wheelbase + p.roller_radius, p.half_gauge + 0.12, bodies::tableHeight(p),
          axleHeight(p) + bodies::barHeightAboveAxle() + 0.01};
}

}  // namespace rrw::ui
