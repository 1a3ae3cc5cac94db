#pragma once
// What MultiFloorAmcl tells its user besides AMCL's own status: where the
// robot is in the building (on a floor, between floors, on a floor without
// a map) and how the filter on the current floor was started.
#include <cstddef>
#include <cstdint>
#include <optional>

#include "travkit/localization/amcl.hpp"

namespace travkit::localization {

/// Where the robot is, as the floor events put it.
enum class FloorPhase : std::uint8_t {
  kNotInitialized,  ///< no initialize(), initialize_global() or arrival yet: no floor
  kOnFloor,         ///< on `floor`, whose AMCL fuses the scans
  kBetweenFloors,   ///< on stairs or in a lift (FloorState::kOnStairs): scans are not fused, odometry is kept
  kNoMap,           ///< on `floor`, which has no map or one without a free cell: nothing is fused
};

/// How the filter on the current floor was started.
enum class FloorEntry : std::uint8_t {
  kNone,          ///< no filter runs (not initialised, between floors, no map)
  kGivenPose,     ///< by the user's initialize(floor, mean, covariance)
  kGivenGlobal,   ///< by the user's initialize_global(floor)
  kAtLink,        ///< switched floor: a Gaussian around the arrival end of the link it came through
  kGlobalNoLink,  ///< switched floor: globally on it, no link known for the way taken
};

/// The state of a MultiFloorAmcl after its last call.
struct FloorLocalizationStatus {
  FloorPhase phase = FloorPhase::kNotInitialized;
  /// kOnFloor, kNoMap: the current floor id; kBetweenFloors: the floor left.
  std::optional<int> floor;
  FloorEntry entry = FloorEntry::kNone;
  /// With kAtLink: the link's index in the map source (FloorLinkEnd::link).
  std::optional<std::size_t> link;
  /// Filter runs (kUpdated or kMotionOnly) on this floor since its start:
  /// how far a freshly switched filter has come.
  std::size_t updates_on_floor = 0;
  /// What the current floor's AMCL did at the last update() it was given.
  AmclStatus amcl = AmclStatus::kNotInitialized;
  /// That AMCL's state(); kNotInitialized while no filter runs.
  LocalizationState state = LocalizationState::kNotInitialized;
};

/// Counts since construction.
struct MultiFloorAmclStats {
  std::size_t floor_estimates = 0;          ///< accepted estimates given to update_floor()
  std::size_t floor_estimates_ignored = 0;  ///< estimates of rejected barometer samples
  std::size_t transitions = 0;              ///< changes of floor taken (events and estimates without one)
  std::size_t inits_at_link = 0;            ///< arrivals started at a link's end (FloorEntry::kAtLink)
  std::size_t inits_global = 0;             ///< arrivals started globally (FloorEntry::kGlobalNoLink)
  std::size_t arrivals_moved_by_odometry = 0;  ///< link arrivals moved on by the odometry since t_end_s (no replay)
  std::size_t arrivals_replayed = 0;  ///< link arrivals started at t_end_s and caught up by replaying the scans since
  std::size_t scans_replayed = 0;     ///< scans between floors replayed through an arrival's filter
  std::size_t arrivals_without_map = 0;     ///< arrivals on a floor without a usable map (FloorPhase::kNoMap)
  std::size_t transitions_after_gap = 0;    ///< after_gap or ended_by_gap: the way is unknown, started globally
  std::size_t transitions_from_other_floor = 0;  ///< from_floor was not the floor the filter was on: started globally
  std::size_t floor_changes_without_transition = 0;  ///< an on-floor estimate on another floor with no event
  std::size_t returns_to_same_floor = 0;    ///< between floors, then on the floor left again: its filter continued
  std::size_t floor_maps_built = 0;         ///< AMCLs built (likelihood field, free cells): once per floor
  std::size_t scans_between_floors = 0;     ///< update() calls between floors: scan not fused
  std::size_t scans_without_map = 0;        ///< update() calls on a floor without a map
};

/// A short name of a phase, for logs and CSV columns.
[[nodiscard]] inline const char* to_string(FloorPhase phase) noexcept {
  switch (phase) {
    case FloorPhase::kNotInitialized: return "not_initialized";
    case FloorPhase::kOnFloor: return "on_floor";
    case FloorPhase::kBetweenFloors: return "between_floors";
    case FloorPhase::kNoMap: return "no_map";
  }
  return "unknown";
}

/// A short name of an entry, for logs and CSV columns.
[[nodiscard]] inline const char* to_string(FloorEntry entry) noexcept {
  switch (entry) {
    case FloorEntry::kNone: return "none";
    case FloorEntry::kGivenPose: return "given_pose";
    case FloorEntry::kGivenGlobal: return "given_global";
    case FloorEntry::kAtLink: return "switched_at_link";
    case FloorEntry::kGlobalNoLink: return "switched_global";
  }
  return "unknown";
}

}  // namespace travkit::localization
