// The message adapters over plain structs shaped like ROS 2's generated
// types: built in the main test executable, no ROS needed.
#include "ros2_shaped_messages.hpp"

#define TRAVKIT_ROS_MESSAGE_FAMILIES ros2_shaped::Ros2Messages
#include "message_adapter_tests.hpp"
