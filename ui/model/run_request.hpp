// What a run is asked to do, as a value that crosses to the worker thread by copy.
//
// The model is a choice of ModelKind; each kind maps to one core function with the streaming
// SampleSink shape: runLinear, and runNonlinear on the geometry and creep sources the request
// chooses (by default rrw::GeometryChoice{}, what the CLI's nonlinear commands use), optionally
// with each sample's per-wheel values (wheel_sample.hpp).
#pragma once

#include <QString>
#include <span>
#include <string>
#include <string_view>

#include "model/wheel_sample.hpp"
#include "rrw/linear_response.hpp"
#include "rrw/nonlinear_setup.hpp"
#include "rrw/nonlinear_simulation.hpp"
#include "rrw/parameters.hpp"
#include "rrw/state.hpp"

namespace rrw::ui {

enum class ModelKind { Linear, Nonlinear };

std::span<const ModelKind> availableModels();
QString modelName(ModelKind model);
QString modelShortName(ModelKind model);  // for narrow columns

struct RunRequest {
  int id = 0;  // assigned by the run store
  QString name;
  ModelKind model = ModelKind::Linear;
  ParameterSet parameters;
  double speed = 0;  // m/s
  double duration = 5;  // s
  double step = 1e-3;  // s, output step (and the fixed step of a fixed-step integrator)
  State initial = thesisInitialState();
  LinearMethod linearMethod = LinearMethod::Exact;
  // Nonlinear model: adaptive Dormand-Prince (output every `step`) or RK4 at `step` (NLINMOD).
  IntegratorKind nonlinearIntegrator = IntegratorKind::DormandPrince;
  // Nonlinear model: contact geometry (cone or Appendix C table) and creep coefficients
  // (constant or Hertz/Kalker per wheel); core's defaults, so the GUI follows the CLI.
  GeometryChoice geometry{};
  NonlinearOptions nonlinearOptions{};
  // Nonlinear model: stream the per-wheel values (forces, creepages, saturation, contact angle)
  // with every sample, for the wheel panels and the export. One extra evaluation per sample.
  bool wheelDiagnostics = true;
  // Wall-clock pacing: simulated seconds per wall second (1 = real time, as the rig ran);
  // 0 runs as fast as the machine goes.
  double pace = 0;
};

// The most samples a run may keep: history is bounded (56 bytes a sample, so ~56 MB a run, and
// 200 bytes more with wheel values: ~256 MB for the longest nonlinear run with diagnostics).
inline constexpr double kMaxSamplesPerRun = 1e6;

// Checks the request as core does, plus the history bound. Throws InputError.
void validate(const RunRequest& r);

// True when the run produces per-wheel values (a nonlinear run that asks for them).
bool hasWheelValues(const RunRequest& r);

using WheelSampleSink = std::function<bool(const Sample&, const WheelSample&)>;

// Runs the requested model, streaming into `sink` (false from the sink cancels). Returns false if
// cancelled. Throws InputError for a request core rejects.
bool runModel(const RunRequest& r, const SampleSink& sink);
// The same; a run with wheel values streams each sample with them into `withWheels` instead.
// `endNote`, when given, receives what a completed nonlinear run's end says beyond "completed":
// that it stopped at a flange climb / derailment (and when), or when flange contact first came.
bool runModel(const RunRequest& r, const SampleSink& sink, const WheelSampleSink& withWheels,
              std::string* endNote = nullptr);

}  // namespace rrw::ui
