#pragma once
// Umbrella header of the Point-cloud Fast Filter (paper 000, Sec. III).
#include "travkit/pff/angle_bins.hpp"
#include "travkit/pff/bin_accumulator.hpp"
#include "travkit/pff/block_kernel.hpp"
#include "travkit/pff/depth_image_filter.hpp"
#include "travkit/pff/fast_atan2.hpp"
#include "travkit/pff/filter.hpp"
#include "travkit/pff/frame_stats.hpp"
#include "travkit/pff/params.hpp"
#include "travkit/pff/point_transform.hpp"
#include "travkit/pff/scan_conversion.hpp"
#include "travkit/pff/vertical_bands.hpp"
