// What the live rig's recent motion is, from a bounded window of its lateral displacement: the
// three things the thesis's experimenters watched for (4.3): a truck that settles (stable),
// sustained oscillation without flange contact (small-amplitude hunting), and flange contact.
#pragma once

#include <span>
#include <string_view>

namespace rrw {

enum class LiveClass {
  Stable,  // centred, or the oscillation is dying out
  SmallAmplitudeHunting,  // sustained, no flange contact in the window
  FlangeContact,  // a wheel reached its flange in the window
  Derailed,  // a wheelset left the geometry's range: the rig stops until re-centred
};

struct LiveClassification {
  LiveClass cls = LiveClass::Stable;
  bool decaying = false;  // Stable because the oscillation is dying out (not yet settled)
  double amplitude = 0;  // m: half peak-to-peak of x_T over the last window
  double frequency = 0;  // rad/s: from the spacing of the extrema in the last window; 0 if < 2
};

struct LiveClassifierSettings {
  double window = 4.0;  // s: the last window; its two halves are compared
  // Below this amplitude the truck counts as centred (m). 0.05 mm in model scale: an order below
  // the smallest limit cycle the model shows (0.0006 ft = 0.18 mm, docs/nonlinear-model.md).
  double centred_amplitude = 5e-5;
  // The second half's amplitude below this fraction of the first half's: dying out. A limit
  // cycle's halves agree within 1%; the slowest decay seen below the small-amplitude band (20 ft/s,
  // bearings sticking) loses 15% in 2 s.
  double decay_ratio = 0.95;
};

// `t`, `x` (m) in time order, `flange` true where a wheel was in flange contact. Looks at the last
// window before t.back() (less when there is less data).
LiveClassification classifyLiveWindow(std::span<const double> t, std::span<const double> x,
                                      std::span<const bool> flange,
                                      const LiveClassifierSettings& s = {});

}  // namespace rrw
