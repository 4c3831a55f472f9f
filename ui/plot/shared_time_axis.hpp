// The time axis that stacked panels share: the truck's three and the wheels' six. A drag or zoom
// on any panel moves every panel; once the user has zoomed or panned (userView), live data stop
// refitting the view until Reset; the user's own changes are reported, while a refit's or
// follow()'s (the other plot's zoom, linked by MainWindow) are not, so two linked plots do not
// echo each other.
#pragma once

#include <QPair>
#include <functional>
#include <vector>

class QCPAxis;

namespace rrw::ui {

class SharedTimeAxis {
 public:
  // `axes`: each panel's time axis, panel 0 first (its changes are the ones reported).
  // `userChanged` gets lo, hi (s) of each change while userView() and not following.
  SharedTimeAxis(std::vector<QCPAxis*> axes, std::function<void(double, double)> userChanged);

  QPair<double, double> range() const;  // the time shown, s
  // Every panel to lo..hi (a refit), without the per-panel syncing round trips.
  void setRange(double lo, double hi);
  // Shows lo..hi as a user zoom would, without reporting it; false (nothing done) unless hi > lo.
  bool follow(double lo, double hi);

  bool userView() const { return userView_; }
  void setUserView(bool user) { userView_ = user; }

 private:
  std::vector<QCPAxis*> axes_;
  std::function<void(double, double)> userChanged_;
  bool userView_ = false;
  bool syncing_ = false;
  bool following_ = false;
};

}  // namespace rrw::ui
