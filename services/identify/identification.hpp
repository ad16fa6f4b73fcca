// One run of auv_identify, computation only: the PRBS experiment on the plant, a second record
// (seed + 1) to validate on data not used in the fit, the fit, and beside it the Nomoto-derived
// model, with the step responses and prediction errors the report and the model file show.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "auv/common/mission_config.hpp"
#include "experiment.hpp"
#include "yaw_identification.hpp"
#include "yaw_model.hpp"

namespace auv::identify {

struct Identification {
  ExperimentSpec spec;
  double amplitude_deg = 0;  // spec's amplitude as asked for, as the report says it
  Structure structure = kDefaultStructure;
  PlantRecord experiment, validation;
  YawFit fit;
  YawModelParams model;  // the fit at the mission's speed, with its produced_by
  // The Nomoto-derived model (vehicle-models.md 2b), as config/models/nps_auv_u1_5.yaml.
  YawModelParams nomoto;
  mpc::DiscreteYawModel nomoto_d;
  // Step responses of the yaw rate to +1 deg from rest over 120 s (step_n samples).
  std::size_t step_n = 0;
  std::vector<double> step_plant, step_fit, step_nomoto;
  // RMS prediction errors on the validation record, 1 step and the MPC horizon (hp steps).
  int hp = 0;
  PredictionError one_fit, one_nomoto, hp_fit, hp_nomoto;
};

Identification run_identification(const MissionConfig& mission, const ExperimentSpec& spec, double amplitude_deg,
                                  Structure structure, const std::string& produced_by);

}  // namespace auv::identify
