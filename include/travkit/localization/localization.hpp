#pragma once
// Umbrella header of travkit's pose blocks: the generic EKF and its models
// (the 10-state UAV EKF of paper 003, the attitude and vertical channel),
// AMCL on a 2D occupancy grid (motion models, likelihood field on an exact
// distance transform, KLD sampling, low-variance resampling, augmented MCL),
// AMCL across the floors of a building (one filter per floor's map, switched
// by the barometric floor events), the AMCL-EKF hybrid 6-DOF pose of paper
// 002, and the CARMEN log reader.
#include "travkit/localization/amcl.hpp"
#include "travkit/localization/amcl_params.hpp"
#include "travkit/localization/attitude_height_estimate.hpp"
#include "travkit/localization/carmen_log.hpp"
#include "travkit/localization/chi_square.hpp"
#include "travkit/localization/distance_transform.hpp"
#include "travkit/localization/ekf.hpp"
#include "travkit/localization/floor_localization_status.hpp"
#include "travkit/localization/floor_map_source.hpp"
#include "travkit/localization/hybrid_pose.hpp"
#include "travkit/localization/likelihood_field.hpp"
#include "travkit/localization/models/attitude_vertical_model.hpp"
#include "travkit/localization/models/component_measurement.hpp"
#include "travkit/localization/models/constant_velocity.hpp"
#include "travkit/localization/models/range_bearing_measurement.hpp"
#include "travkit/localization/models/uav_model.hpp"
#include "travkit/localization/models/uav_observation.hpp"
#include "travkit/localization/models/unicycle_model.hpp"
#include "travkit/localization/motion_model_differential.hpp"
#include "travkit/localization/motion_model_omni.hpp"
#include "travkit/localization/motion_model_params.hpp"
#include "travkit/localization/multi_floor_amcl.hpp"
#include "travkit/localization/multi_floor_amcl_params.hpp"
#include "travkit/localization/particle_clusters.hpp"
#include "travkit/localization/particle_kld.hpp"
#include "travkit/localization/particle_resampling.hpp"
#include "travkit/localization/particle_rng.hpp"
#include "travkit/localization/pose2_estimate.hpp"
#include "travkit/localization/pose3_estimate.hpp"
