#pragma once
// Umbrella header of travkit's floor detection (paper 001, Sec. V-C to V-E):
// the barometric Gaussian-mixture floor estimator with drift tracking, the
// elevator detector from vertical acceleration, and the hypsometric formula.
#include "travkit/floors/barometric_floor_estimator.hpp"
#include "travkit/floors/elevator_detector.hpp"
#include "travkit/floors/elevator_params.hpp"
#include "travkit/floors/elevator_ride.hpp"
#include "travkit/floors/floor_estimate.hpp"
#include "travkit/floors/floor_estimator_params.hpp"
#include "travkit/floors/floor_mixture.hpp"
#include "travkit/floors/low_pass_filter.hpp"
#include "travkit/floors/pressure_altitude.hpp"
#include "travkit/floors/ramp_response.hpp"
#include "travkit/floors/ride_barometer.hpp"
#include "travkit/floors/sample_guard.hpp"
#include "travkit/floors/transition_history.hpp"
#include "travkit/floors/windowed_variance.hpp"
