#include "live/live_demo.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QPalette>
#include <QPushButton>
#include <QVBoxLayout>
#include <cmath>

#include "live/live_rig_panel.hpp"
#include "rrw/presets.hpp"
#include "rrw/thesis_tables.hpp"

namespace rrw::ui {
namespace {

constexpr double ft = kMetresPerFoot;
const QString kThesisTruck = QStringLiteral("vt-1989");
const QString kThreeBars = QStringLiteral("vt-1989-yaw350-warp682.8");
const QString kOneBar = QStringLiteral("vt-1989-yaw350-warp227.6");

// Step 2's search, as the experimenters did it (4.3): from here up in 1 ft/s steps, re-centre
// and push at each speed, watch 4 s.
constexpr double kSearchFrom = 34 * ft, kSearchTo = 50 * ft, kSearchStep = 1 * ft;
constexpr double kWatch = 4.0;  // s after each push

bool applied(const LiveStatus& s, std::uint64_t seq) { return s.last_applied >= seq; }

}  // namespace

LiveDemo::LiveDemo(LiveRigPanel& panel) : QObject(&panel), panel_(panel) {
  auto kickOnceAfter = [](double settle) {
    return [settle](LiveDemo& d, const LiveStatus& s) { d.kickOnce(s, settle); };
  };
  steps_.push_back({tr("The roller rig"), {kThesisTruck, 20 * ft, true, true}, kickOnceAfter(2)});
  steps_.push_back({tr("Find the hunting speed"),
                    {kThesisTruck, kSearchFrom, true, true},
                    [](LiveDemo& d, const LiveStatus& s) {
                      if (d.found_ || d.reachedAt_ < 0) return;
                      if (!d.kicked_) {
                        if (s.t - d.reachedAt_ < 0.5) return;
                        d.panel_.recentre();
                        d.panel_.kick();
                        d.kicked_ = true;
                        d.nextKickAt_ = s.t + kWatch;
                        return;
                      }
                      // Flange contact that lasts, not the push's first swing: judged after 2 s.
                      if (s.motion.cls == LiveClass::FlangeContact && s.t > d.nextKickAt_ - 2) {
                        d.found_ = s.speed;
                        d.panel_.setSpeedTarget(s.speed);  // hold it there
                        emit d.textChanged();
                        return;
                      }
                      if (s.t < d.nextKickAt_) return;
                      if (s.speed_target + kSearchStep > kSearchTo + 1e-9) return;
                      d.panel_.setSpeedTarget(s.speed_target + kSearchStep);
                      d.entrySeq_ = d.panel_.lastPosted();
                      d.reachedAt_ = -1;
                      d.kicked_ = false;
                    }});
  steps_.push_back({tr("Stable past the hunting speed \u2014 until kicked"),
                    {kThesisTruck, 40 * ft, true, true},
                    kickOnceAfter(5)});
  steps_.push_back(
      {tr("Warp stiffness: three warp bars"), {kThreeBars, 37 * ft, true, true}, kickOnceAfter(1)});
  steps_.push_back(
      {tr("Warp stiffness: one warp bar"), {kOneBar, 37 * ft, false, true}, kickOnceAfter(1)});
  steps_.push_back(
      {tr("Compare with the rig (Table 4)"), {kThesisTruck, 20 * ft, true, false}, {}});
  connect(&panel_, &LiveRigPanel::statusUpdated, this, &LiveDemo::onStatus);
  // The linear critical speeds of Table 4's setups, for the last step's table.
  for (const auto& row : thesis::table8Hunting()) {
    const auto name = setupPresetName(row.yaw_stiffness_lbft, row.warp_stiffness_lbft);
    const auto p = findPreset(name);
    critical_.push_back(p ? LiveSimulation::criticalSpeedOf(p->values) : std::nullopt);
  }
}

int LiveDemo::stepCount() const { return static_cast<int>(steps_.size()); }

QString LiveDemo::title(int step) const {
  if (step < 0 || step >= stepCount()) return {};
  return tr("%1. %2").arg(step + 1).arg(steps_[step].title);
}

LiveDemo::Plan LiveDemo::plan(int step) const {
  return step >= 0 && step < stepCount() ? steps_[step].plan : Plan{};
}

QString LiveDemo::text(int step) const {
  const auto v = [this](double si) { return panel_.speedString(si); };
  switch (step) {
    case 0:
      return tr("<p>The 1/5-scale truck runs on rollers that turn at the <b>roller speed</b>. The "
                "program solves the thesis's nonlinear model as it goes, in real time.</p>"
                "<p>At %1 the demo gives the truck a push sideways (%2), as the experimenters did "
                "by hand. Watch the top plot: the swaying <b>dies away</b> &mdash; the truck is "
                "<b>stable</b>.</p>")
          .arg(v(20 * ft), panel_.smallLengthString(3e-3));
    case 1: {
      QString t =
          tr("<p>The thesis found the hunting speed by raising the speed slowly and "
             "nudging the truck (4.3). The demo does the same: from %1 up in steps of "
             "%2, it centres the truck and pushes it at each speed.</p>"
             "<p>First the swaying no longer dies out (<b>small-amplitude hunting</b>, "
             "orange); then the wheels hit their <b>flanges</b> (red, the dashed lines).</p>")
              .arg(v(kSearchFrom), v(kSearchStep));
      if (found_)
        t += tr("<p><b>Flange contact at %1: the hunting speed of this truck in the model.</b> "
                "The rig measured 36 ft/s (Table 4).</p>")
                 .arg(v(*found_));
      return t;
    }
    case 2:
      return tr("<p>Now the truck starts <b>centred</b> and the speed rises to %1, above the "
                "hunting speed just found. It keeps running straight: nothing disturbs it.</p>"
                "<p>The thesis saw the same: <i>\u201cthe truck would appear stable and centered "
                "on the rollers. Any type of input applied to the truck would cause it to "
                "violently begin oscillating\u201d</i>. In 5 s the demo kicks it (or press "
                "<b>K</b>).</p>")
          .arg(v(40 * ft));
    case 3:
      return tr("<p>Three warp bars per side (K<sub>w</sub> = 682.8 lbf ft/rad) at %1. After the "
                "push the swaying shrinks to a small sway: <b>no flange contact</b>. The linear "
                "critical speed of this setup is shown top right.</p>")
          .arg(v(37 * ft));
    case 4:
      return tr(
          "<p>Two bars unbolted while it runs: one warp bar (K<sub>w</sub> = 227.6). Same "
          "speed, same push: now the truck <b>hunts into flange contact</b>. A softer warp "
          "suspension lowers the hunting speed &mdash; the thesis's Table 4: 33 ft/s with "
          "one bar, 41 ft/s with three.</p>");
    case 5: return comparisonTable();
    default: return {};
  }
}

QString LiveDemo::comparisonTable() const {
  QString rows;
  const auto table = thesis::table8Hunting();
  for (std::size_t i = 0; i < table.size(); ++i) {
    const auto& r = table[i];
    const bool thesisTruck = r.yaw_stiffness_lbft == 350.0 && r.warp_stiffness_lbft == 455.2;
    rows += QStringLiteral(
                "<tr><td nowrap>%1/%2</td><td align=center><b>%3</b></td>"
                "<td align=center>%4</td><td align=center>%5</td>"
                "<td align=center>%6</td></tr>")
                .arg(r.yaw_stiffness_lbft)
                .arg(r.warp_stiffness_lbft)
                .arg(r.experiment_ft_s)
                .arg(r.nlinmod_ft_s)
                .arg(critical_[i] ? QString::number(*critical_[i] / ft, 'f', 1) : tr("\u2014"))
                .arg(thesisTruck && found_ ? QString::number(*found_ / ft, 'f', 0) : QString());
  }
  return tr("<p>Hunting speeds, ft/s. <b>Rig</b>: measured (thesis Table 4). <b>NLINMOD</b>: "
            "the thesis's program (Table 8). <b>Linear</b>: linear critical speed. <b>Found</b>: "
            "step 2 here.</p>"
            "<table cellspacing=0 cellpadding=3 border=1 style=\"font-size:14pt\">"
            "<tr><th>K\u03b8/Kw</th><th>Rig</th><th>NLINMOD</th><th>Linear</th><th>Found</th>"
            "</tr>%1</table>"
            "<p>Stiffer bars: a higher hunting speed, on the rig and in the models.</p>")
      .arg(rows);
}

void LiveDemo::next() { goTo(step_ + 1); }
void LiveDemo::back() { goTo(std::max(0, step_ - 1)); }

void LiveDemo::goTo(int step) {
  if (step < 0 || step >= stepCount()) return;
  step_ = step;
  enter(step);
  emit textChanged();
}

void LiveDemo::stopDemo() { step_ = -1; }

void LiveDemo::enter(int step) {
  const Plan& p = steps_[step].plan;
  if (step == 1) found_.reset();
  if (panel_.setupName() != p.setup) panel_.setSetup(p.setup);
  if (p.recentre) panel_.recentre();
  panel_.setKick(KickKind::Displacement, 3e-3);
  panel_.setSpeedTarget(p.speed);
  entrySeq_ = panel_.lastPosted();
  reachedAt_ = -1;
  kicked_ = false;
  if (!panel_.isRunning()) panel_.start();
}

void LiveDemo::kickOnce(const LiveStatus& s, double settle) {
  if (kicked_ || reachedAt_ < 0 || s.t - reachedAt_ < settle) return;
  panel_.kick();
  kicked_ = true;
}

void LiveDemo::onStatus(const LiveStatus& s) {
  if (step_ < 0 || !applied(s, entrySeq_)) return;
  if (reachedAt_ < 0 && std::abs(s.speed - s.speed_target) < 1e-9) reachedAt_ = s.t;
  if (steps_[step_].tick) steps_[step_].tick(*this, s);
}

LiveDemoPane::LiveDemoPane(LiveDemo& demo, QWidget* parent) : QWidget(parent), demo_(demo) {
  // One pale background behind the whole pane (a style sheet would paint each label apart).
  setAutoFillBackground(true);
  QPalette pal = palette();
  pal.setColor(QPalette::Window, QColor(0xff, 0xfb, 0xe6));
  setPalette(pal);
  auto* layout = new QVBoxLayout(this);
  counter_ = new QLabel;
  QFont cf = font();
  cf.setPointSize(14);
  counter_->setFont(cf);
  counter_->setStyleSheet(QStringLiteral("color: #666"));
  title_ = new QLabel;
  QFont f = font();
  f.setPointSize(20);
  f.setBold(true);
  title_->setFont(f);
  title_->setWordWrap(true);
  text_ = new QLabel;
  QFont tf = font();
  tf.setPointSize(16);
  text_->setFont(tf);
  text_->setWordWrap(true);
  text_->setTextFormat(Qt::RichText);
  text_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  layout->addWidget(counter_);
  layout->addWidget(title_);
  layout->addWidget(text_, 1);
  auto* buttons = new QHBoxLayout;
  back_ = new QPushButton(tr("\u25c0  Back"));
  next_ = new QPushButton(tr("Next  \u25b6"));
  close_ = new QPushButton(tr("End demo"));
  QFont bf = font();
  bf.setPointSize(18);
  for (auto* b : {back_, next_}) {
    b->setFont(bf);
    b->setMinimumHeight(56);
    buttons->addWidget(b);
  }
  next_->setDefault(true);
  layout->addLayout(buttons);
  close_->setMinimumHeight(40);
  layout->addWidget(close_);
  connect(next_, &QPushButton::clicked, &demo_, &LiveDemo::next);
  connect(back_, &QPushButton::clicked, &demo_, &LiveDemo::back);
  connect(close_, &QPushButton::clicked, this, &LiveDemoPane::closeRequested);
  connect(&demo_, &LiveDemo::textChanged, this, &LiveDemoPane::refresh);
  refresh();
}

void LiveDemoPane::refresh() {
  const int s = demo_.currentStep();
  counter_->setText(tr("Guided demo \u2014 step %1 of %2").arg(s + 1).arg(demo_.stepCount()));
  title_->setText(demo_.title(s));
  text_->setText(demo_.text(s));
  back_->setEnabled(s > 0);
  next_->setEnabled(s + 1 < demo_.stepCount());
}

QString LiveDemoPane::shownTitle() const { return title_->text(); }
QString LiveDemoPane::shownText() const { return text_->text(); }

}  // namespace rrw::ui
