#pragma once
// The ready scenes, each a function returning a SceneWithInfo:
// fig6_static_scene(), office_scene(), stairs_scene() (paper 000) and
// sales_floor_scene() (paper 003). Built from the furniture.hpp helpers.
#include "travkit/sim/paper000_scenes.hpp"
#include "travkit/sim/sales_floor_scene.hpp"
#include "travkit/sim/scene_info.hpp"
