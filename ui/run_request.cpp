#include "run_request.hpp"

#include <QObject>
#include <array>
#include <cmath>

namespace rrw::ui {

namespace {
constexpr std::array<ModelKind, 1> kModels{ModelKind::Linear};

LinearRunSettings linearSettings(const RunRequest& r) {
  LinearRunSettings s;
  s.speed = r.speed;
  s.duration = r.duration;
  s.step = r.step;
  s.initial = r.initial;
  s.method = r.linearMethod;
  return s;
}
}  // namespace

std::span<const ModelKind> availableModels() { return kModels; }

QString modelName(ModelKind model) {
  switch (model) {
    case ModelKind::Linear: return QObject::tr("Linear (LINMOD)");
  }
  return {};
}

QString modelShortName(ModelKind model) {
  switch (model) {
    case ModelKind::Linear: return QObject::tr("linear");
  }
  return {};
}

void validate(const RunRequest& r) {
  switch (r.model) {
    case ModelKind::Linear: validate(linearSettings(r)); break;
  }
  if (r.duration / r.step + 1 > kMaxSamplesPerRun)
    throw InputError("duration/step gives more than 1e6 samples, the most a run keeps; "
                     "use a larger step or a shorter duration");
  if (!std::isfinite(r.pace) || r.pace < 0)
    throw InputError("pace must be 0 (as fast as possible) or a positive speed-up factor");
  if (auto issues = rrw::validate(r.parameters.values); !issues.empty())
    throw InputError(issues.front().message);
}

bool runModel(const RunRequest& r, const SampleSink& sink) {
  switch (r.model) {
    case ModelKind::Linear: return runLinear(r.parameters.values, linearSettings(r), sink);
  }
  return false;
}

}  // namespace rrw::ui
