#pragma once
// Umbrella header of travkit's file readers and writers: PCD point clouds
// (ascii, binary, binary_compressed) and greyscale netpbm images.
#include "travkit/io/lzf.hpp"
#include "travkit/io/pcd.hpp"
#include "travkit/io/pcd_data.hpp"
#include "travkit/io/pcd_header.hpp"
#include "travkit/io/pcd_write.hpp"
#include "travkit/io/pnm.hpp"
