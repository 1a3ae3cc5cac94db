#pragma once
// Umbrella header of travkit's pictures: RGB images, colour maps, top views.
#include "travkit/viz/colormap.hpp"
#include "travkit/viz/image.hpp"
#include "travkit/viz/top_view.hpp"
