#pragma once
// Umbrella header of travkit's file readers and writers: PCD point clouds
// (ascii, binary, binary_compressed), PLY, raw point records and greyscale
// netpbm images. The PNG reader, png_depth.hpp, is left out: it needs
// libpng (the travkit::png component).
#include "travkit/io/byte_order.hpp"
#include "travkit/io/depth_metres.hpp"
#include "travkit/io/lzf.hpp"
#include "travkit/io/pcd.hpp"
#include "travkit/io/pcd_data.hpp"
#include "travkit/io/pcd_header.hpp"
#include "travkit/io/pcd_write.hpp"
#include "travkit/io/ply.hpp"
#include "travkit/io/ply_header.hpp"
#include "travkit/io/pnm.hpp"
#include "travkit/io/raw_points.hpp"
