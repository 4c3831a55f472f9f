#include "model/run_request.hpp"

#include <QObject>
#include <array>
#include <cmath>
#include <cstdio>

namespace rrw::ui {

namespace {
constexpr std::array<ModelKind, 2> kModels{ModelKind::Linear, ModelKind::Nonlinear};

LinearRunSettings linearSettings(const RunRequest& r) {
  LinearRunSettings s;
  s.speed = r.speed;
  s.duration = r.duration;
  s.step = r.step;
  s.initial = r.initial;
  s.method = r.linearMethod;
  return s;
}

NonlinearRunSettings nonlinearSettings(const RunRequest& r) {
  NonlinearRunSettings s;
  s.speed = r.speed;
  s.duration = r.duration;
  s.initial = r.initial;
  s.integrator = r.nonlinearIntegrator;
  s.step = r.step;
  s.output_interval = r.step;
  s.diagnostics = hasWheelValues(r);
  return s;
}

void validateNonlinear(const RunRequest& r) {
  requirePositiveSpeed(r.speed);
  if (!std::isfinite(r.duration) || r.duration <= 0)
    throw InputError("duration must be a finite number of seconds greater than zero");
  if (!std::isfinite(r.step) || r.step <= 0)
    throw InputError("step must be a finite number of seconds greater than zero");
  if (!r.initial.allFinite()) throw InputError("initial state must be finite");
}
// What a user needs to know of how a nonlinear run ended, in one line; empty when nothing
// happened beyond reaching the duration.
std::string nonlinearEndNote(const NonlinearRunResult& res) {
  char first[96] = "";
  if (res.first_flange_contact)
    std::snprintf(first, sizeof first, "first flange contact at t = %.3f s (%d onsets)",
                  *res.first_flange_contact, res.flange_contact_onsets);
  switch (res.status) {
    case rrw::RunStatus::FlangeClimbDerailment: return "flange climb / derailment: " + res.message;
    case rrw::RunStatus::FlangeContact:
    case rrw::RunStatus::Completed: return first;
    default: return {};
  }
}
}  // namespace

std::span<const ModelKind> availableModels() { return kModels; }

QString modelName(ModelKind model) {
  switch (model) {
    case ModelKind::Linear: return QObject::tr("Linear (LINMOD)");
    case ModelKind::Nonlinear: return QObject::tr("Nonlinear (NLINMOD)");
  }
  return {};
}

QString modelShortName(ModelKind model) {
  switch (model) {
    case ModelKind::Linear: return QObject::tr("linear");
    case ModelKind::Nonlinear: return QObject::tr("nonlinear");
  }
  return {};
}

void validate(const RunRequest& r) {
  switch (r.model) {
    case ModelKind::Linear: validate(linearSettings(r)); break;
    case ModelKind::Nonlinear: validateNonlinear(r); break;
  }
  if (r.duration / r.step + 1 > kMaxSamplesPerRun)
    throw InputError(
        "duration/step gives more than 1e6 samples, the most a run keeps; "
        "use a larger step or a shorter duration");
  if (!std::isfinite(r.pace) || r.pace < 0)
    throw InputError("pace must be 0 (as fast as possible) or a positive speed-up factor");
  if (auto issues = rrw::validate(r.parameters.values); !issues.empty())
    throw InputError(issues.front().message);
}

bool hasWheelValues(const RunRequest& r) {
  return r.model == ModelKind::Nonlinear && r.wheelDiagnostics;
}

bool runModel(const RunRequest& r, const SampleSink& sink) { return runModel(r, sink, {}); }

bool runModel(const RunRequest& r, const SampleSink& sink, const WheelSampleSink& withWheels,
              std::string* endNote) {
  switch (r.model) {
    case ModelKind::Linear: return runLinear(r.parameters.values, linearSettings(r), sink);
    case ModelKind::Nonlinear: {
      NonlinearSetup setup;
      try {
        setup = makeNonlinearSetup(r.parameters.values, r.nonlinearOptions, r.geometry);
      } catch (const std::exception& e) {
        // A source that cannot be built (the table resource missing or unreadable) is the
        // request's problem, reported as such, never a crash on the worker.
        throw InputError(std::string("nonlinear model: ") + e.what());
      }
      NonlinearRunSettings settings = nonlinearSettings(r);
      NonlinearRunResult res;
      if (settings.diagnostics && withWheels) {
        res = runNonlinear(*setup.model, settings, [&](const NonlinearSample& s) {
          return withWheels(Sample{s.t, s.q}, wheelSample(s));
        });
      } else {
        settings.diagnostics = false;
        res = runNonlinear(*setup.model, settings, sink);
      }
      if (endNote) *endNote = nonlinearEndNote(res);
      switch (res.status) {
        case rrw::RunStatus::Cancelled: return false;
        case rrw::RunStatus::Completed:
        case rrw::RunStatus::FlangeContact:
        // A derailment is a result, not a failure: the samples end where the wheelset left the
        // contact geometry.
        case rrw::RunStatus::FlangeClimbDerailment: return true;
        case rrw::RunStatus::BlowUp:
        case rrw::RunStatus::StepSizeUnderflow:
        case rrw::RunStatus::ModelError:
        case rrw::RunStatus::InvalidInput: throw InputError(res.message);
      }
      return true;
    }
  }
  return false;
}

}  // namespace rrw::ui
