// What a run is asked to do, as a value that crosses to the worker thread by copy.
//
// The model is a choice of ModelKind; each kind maps to one core function with the streaming
// SampleSink shape: runLinear, and runNonlinear on the geometry and creep sources that the CLI's
// nonlinear commands use by default (rrw::GeometryChoice{}).
#pragma once

#include <QString>
#include <span>
#include <string_view>

#include "rrw/linear_response.hpp"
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
  double speed = 0;     // m/s
  double duration = 5;  // s
  double step = 1e-3;   // s, output step (and the fixed step of a fixed-step integrator)
  State initial = thesisInitialState();
  LinearMethod linearMethod = LinearMethod::Exact;
  // Nonlinear model: adaptive Dormand-Prince (output every `step`) or RK4 at `step` (NLINMOD).
  IntegratorKind nonlinearIntegrator = IntegratorKind::DormandPrince;
  // Wall-clock pacing: simulated seconds per wall second (1 = real time, as the rig ran);
  // 0 runs as fast as the machine goes.
  double pace = 0;
};

// The most samples a run may keep: history is bounded (56 bytes a sample, so ~56 MB a run).
inline constexpr double kMaxSamplesPerRun = 1e6;

// Checks the request as core does, plus the history bound. Throws InputError.
void validate(const RunRequest& r);

// Runs the requested model, streaming into `sink` (false from the sink cancels). Returns false if
// cancelled. Throws InputError for a request core rejects.
bool runModel(const RunRequest& r, const SampleSink& sink);

}  // namespace rrw::ui
