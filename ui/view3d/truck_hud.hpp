// The overlay drawn over the 3D view: what is shown (time, speed, playback), by how much the
// displacements are exaggerated, the true values, and a colour legend of the bodies. An OSG
// camera in window pixels, drawn after the scene.
#pragma once

#include <optional>
#include <osg/Camera>
#include <osg/Geode>
#include <osg/ref_ptr>
#include <osgText/Text>
#include <utility>
#include <vector>

#include "truck_scene.hpp"

namespace rrw::ui {

class TruckHud {
 public:
  TruckHud();

  osg::Camera* camera() const { return camera_.get(); }
  void resize(int width, int height, double scale);
  void setStatus(const HudStatus& status);
  // Metres of arrow per newton, when force arrows are shown (the legend gives their scale).
  void setForceScale(std::optional<double> metresPerNewton);

 private:
  osg::ref_ptr<osgText::Text> makeText(float size, const osg::Vec4& colour);
  void layout();

  osg::ref_ptr<osg::Camera> camera_;
  osg::ref_ptr<osg::Geode> panels_;  // backgrounds and swatches, rebuilt by layout()
  osg::ref_ptr<osg::Geode> texts_;
  osg::ref_ptr<osgText::Text> title_, status_, exaggeration_, values_, note_;
  std::vector<osg::ref_ptr<osgText::Text>> legend_;
  // Every text with its size in logical pixels.
  std::vector<std::pair<osg::ref_ptr<osgText::Text>, float>> sized_;
  std::optional<double> forceScale_;
  bool showContact_ = false;
  int width_ = 640, height_ = 480;
  float statusRight_ = 0;
  std::vector<float> panelKey_;
  double scale_ = 1;
};

}  // namespace rrw::ui
