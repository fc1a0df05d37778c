// What a run directory's report needs beyond the recorded numbers, written into the
// manifest ("report"): the experiment's figures, the events to mark on every chart (node
// times such as a schedule switch or a coupling's start), the unit of each recorded column,
// and the bodies' contact points and couplings for the 3D replay.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dsl/spec/scene.h"
#include "engine/io/recorder.h"

namespace sp::io {

/// SI unit of a recorded column by its signal name ("robot.r_knee.angle[0]" -> "rad",
/// "pg.phase" -> "rad", "robot.base.pos[2]" -> "m"); "1" for a dimensionless quantity and
/// "" when the name does not say (documented in docs/report.md).
std::string signal_unit(const std::string& column);

/// The manifest's "report" object: {"figures", "metrics" (name, reducer, window), "events",
/// "units", "bodies" (contact points), "couplings", "references" (each PD servo's target
/// signal and its joints, element i the reference of joint i), "ground_z"}. Events are node or oscillator parameters of dimension time whose name is
/// `t_on`, `start` or ends in `_at` or `_start`, inside the experiment's duration.
nlohmann::ordered_json report_info(const spec::Scene& scene, const std::vector<Recorder::Column>& columns);

}  // namespace sp::io
