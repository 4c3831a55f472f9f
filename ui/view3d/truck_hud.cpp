#include "truck_hud.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <osg/BlendFunc>
#include <osg/Geometry>
#include <osgText/Font>
#include <string>

#include "rrw/units.hpp"
#include "truck_bodies.hpp"

namespace rrw::ui {
namespace {

const osg::Vec4 kInk(0.08f, 0.09f, 0.12f, 1);
const osg::Vec4 kEmphasis(0.70f, 0.05f, 0.05f, 1);
const osg::Vec4 kPanel(1, 1, 1, 0.80f);

struct LegendEntry {
  const char* label;
  osg::Vec4 colour;
};

std::vector<LegendEntry> legendEntries() {
  const auto& p = bodies::palette();
  return {{"Rollers (the rails)", p.roller}, {"Wheelsets", p.wheel},
          {"Sideframes", p.sideframe},       {"Bolster", p.bolster},
          {"Restraining bar", p.bar},        {"Wheel in flange contact", p.contact}};
}

[[gnu::format(printf, 1, 2)]] std::string format(const char* fmt, ...) {
  char buf[256];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

void addQuad(osg::Geometry* g, float x0, float y0, float x1, float y1, const osg::Vec4& c) {
  auto* v = static_cast<osg::Vec3Array*>(g->getVertexArray());
  auto* col = static_cast<osg::Vec4Array*>(g->getColorArray());
  const auto first = static_cast<GLint>(v->size());
  for (const osg::Vec3& p :
       {osg::Vec3(x0, y0, 0), osg::Vec3(x1, y0, 0), osg::Vec3(x1, y1, 0), osg::Vec3(x0, y1, 0)}) {
    v->push_back(p);
    col->push_back(c);
  }
  g->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, first, 4));
}

}  // namespace

TruckHud::TruckHud() : camera_(new osg::Camera), panels_(new osg::Geode), texts_(new osg::Geode) {
  camera_->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  camera_->setRenderOrder(osg::Camera::POST_RENDER);
  // Nothing to clear: the overlay draws without depth testing. (A mid-frame depth clear makes
  // Mesa's software renderer flush the scene and go over every tile again.)
  camera_->setClearMask(0);
  camera_->setAllowEventFocus(false);
  camera_->setViewMatrix(osg::Matrix::identity());
  osg::StateSet* s = camera_->getOrCreateStateSet();
  s->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
  s->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
  s->setMode(GL_BLEND, osg::StateAttribute::ON);
  s->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
  // Backgrounds first, then the text over them.
  panels_->getOrCreateStateSet()->setRenderBinDetails(10, "RenderBin");
  texts_->getOrCreateStateSet()->setRenderBinDetails(11, "RenderBin");
  camera_->addChild(panels_);
  camera_->addChild(texts_);

  title_ = makeText(17, kInk);
  title_->setText("Roller rig: 1/5-scale three-piece freight truck");
  status_ = makeText(14, kInk);
  exaggeration_ = makeText(16, kEmphasis);
  values_ = makeText(14, kInk);
  note_ = makeText(13, kEmphasis);
  for (const auto& e : legendEntries()) {
    legend_.push_back(makeText(13, kInk));
    legend_.back()->setText(e.label);
  }
  legend_.push_back(makeText(13, kInk));  // the force arrows' entry, filled in by setForceScale
  setStatus({});
}

osg::ref_ptr<osgText::Text> TruckHud::makeText(float size, const osg::Vec4& colour) {
  static const osg::ref_ptr<osgText::Font> font = osgText::readRefFontFile("DejaVuSans.ttf");
  osg::ref_ptr<osgText::Text> t = new osgText::Text;
  if (font) t->setFont(font);
  t->setFontResolution(48, 48);
  t->setCharacterSize(size);  // rescaled by the device-pixel ratio in layout()
  sized_.push_back({t, size});
  t->setColor(colour);
  t->setAlignment(osgText::Text::LEFT_BASE_LINE);
  t->setDataVariance(osg::Object::DYNAMIC);
  texts_->addDrawable(t);
  return t;
}

void TruckHud::resize(int width, int height, double scale) {
  width_ = std::max(1, width);
  height_ = std::max(1, height);
  // The overlay is laid out for a view at least 900 device-independent pixels wide; a narrower
  // view (the docked view beside the plots) shrinks the text rather than clipping the status.
  const double dpr = scale > 0 ? scale : 1.0;
  scale_ = dpr * std::clamp(width_ / (900.0 * dpr), 0.6, 1.0);
  camera_->setProjectionMatrixAsOrtho2D(0, width_, 0, height_);
  statusRight_ = 0;
  layout();
}

void TruckHud::setStatus(const HudStatus& s) {
  // Laying out a text is the expensive part of the overlay: skip texts that did not change.
  bool changed = false;
  auto set = [&changed](osgText::Text* t, const std::string& text) {
    if (t->getText().createUTF8EncodedString() == text) return;
    t->setText(text, osgText::String::ENCODING_UTF8);
    changed = true;
  };
  const double fps = s.speed / kMetresPerFoot;
  set(status_.get(), format("t = %.3f s     V = %.2f ft/s (%.2f m/s)     %s %.1f\xc3\x97", s.time,
                            fps, s.speed, s.playing ? "playing" : "paused", s.playback_rate));
  set(exaggeration_.get(),
      format("Displacements drawn \xc3\x97%g (true values below)", s.exaggeration));
  set(values_.get(), format("x_T = %+.2f mm     yaw \xce\xb8_T = %+.2f mrad     warp \xce\xb8_w = "
                            "%+.2f mrad",
                            s.lateral * 1e3, s.yaw * 1e3, s.warp * 1e3));
  set(note_.get(), s.note);
  if (s.wheel_indicators != showContact_) {
    showContact_ = s.wheel_indicators;
    changed = true;
  }
  if (changed) layout();
}

void TruckHud::setForceScale(std::optional<double> metresPerNewton) {
  forceScale_ = metresPerNewton;
  if (metresPerNewton)
    legend_.back()->setText(
        format("Lateral wheel force (arrow 10 cm = %.0f N)", 0.10 / *metresPerNewton));
  layout();
}

void TruckHud::layout() {
  const auto px = [this](double v) { return static_cast<float>(v * scale_); };
  // Resizing a text re-lays out its glyphs: only on a change of scale, not every frame.
  for (const auto& [t, base] : sized_)
    if (t->getCharacterHeight() != px(base)) t->setCharacterSize(px(base));

  // Status block, measured from the left edge first.
  const float left = px(14), pad = px(9);
  float y = static_cast<float>(height_) - px(14) - pad;
  float right = left;
  auto place = [&](osgText::Text* t, float lineHeight, bool shown) {
    t->setNodeMask(shown ? ~0u : 0u);
    if (!shown) return;
    y -= px(lineHeight);
    t->setPosition({left + pad, y, 0});
    right = std::max(right, t->getBoundingBox().xMax());
    y -= px(5);
  };
  place(title_.get(), 15, true);
  place(status_.get(), 13, true);
  place(exaggeration_.get(), 15, true);
  place(values_.get(), 13, true);
  place(note_.get(), 12, !note_->getText().empty());
  const float statusBottom = y - pad + px(4);
  const float statusTop = static_cast<float>(height_) - px(14);

  // Legend, bottom left: a swatch per body, then the indicator entries when they are in use.
  const std::size_t n = legend_.size() - (forceScale_ ? 0 : 1) - (showContact_ ? 0 : 1);
  const float line = px(19), sw = px(13);
  float ly = px(14) + pad + static_cast<float>(n - 1) * line;
  float legendRight = left;
  auto entries = legendEntries();
  entries.push_back({"", bodies::palette().force});
  std::vector<std::pair<float, osg::Vec4>> swatches;
  for (std::size_t i = 0; i < legend_.size(); ++i) {
    const bool isContact = i + 2 == legend_.size(), isForce = i + 1 == legend_.size();
    const bool shown = (!isContact || showContact_) && (!isForce || forceScale_);
    legend_[i]->setNodeMask(shown ? ~0u : 0u);
    if (!shown) continue;
    legend_[i]->setPosition({left + pad + sw + px(8), ly + px(1), 0});
    legendRight = std::max(legendRight, legend_[i]->getBoundingBox().xMax());
    swatches.push_back({ly, entries[i].colour});
    ly -= line;
  }

  // The status panel only grows (until the next resize), so changing digits do not make it
  // twitch; the geometry is rebuilt only when a panel changed size.
  statusRight_ = std::max(statusRight_, right + pad);
  // The status block sits top right, clear of the rig's stand at the back left of the default
  // view: shift the texts laid out from `left` so the panel ends a margin from the right edge.
  const float shift = static_cast<float>(width_) - px(14) - statusRight_;
  for (auto* t : {title_.get(), status_.get(), exaggeration_.get(), values_.get(), note_.get()}) {
    const osg::Vec3 at = t->getPosition();
    t->setPosition({left + pad + shift, at.y(), 0});
  }
  const std::vector<float> key = {
      static_cast<float>(width_), statusBottom, statusTop, statusRight_, legendRight,
      static_cast<float>(n)};
  if (key == panelKey_) return;
  panelKey_ = key;
  panels_->removeDrawables(0, panels_->getNumDrawables());
  osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
  g->setVertexArray(new osg::Vec3Array);
  g->setColorArray(new osg::Vec4Array, osg::Array::BIND_PER_VERTEX);
  addQuad(g.get(), left + shift, statusBottom, statusRight_ + shift, statusTop, kPanel);
  addQuad(g.get(), left, px(14), legendRight + pad,
          px(14) + 2 * pad + static_cast<float>(n) * line - px(6), kPanel);
  for (const auto& [sy, colour] : swatches) {
    addQuad(g.get(), left + pad - px(1), sy - px(3) - px(1), left + pad + sw + px(1),
            sy - px(3) + sw + px(1), kInk);
    addQuad(g.get(), left + pad, sy - px(3), left + pad + sw, sy - px(3) + sw, colour);
  }
  panels_->addDrawable(g);
}

}  // namespace rrw::ui
