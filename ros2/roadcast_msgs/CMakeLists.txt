# RoadCast's messages for a ROS 2 workspace (colcon build --packages-select roadcast_msgs). Not
# part of RoadCast's own build: no ROS 2 is packaged for Debian 12; RoadCast's tests check these
# files against idl/roadcast.idl field for field instead (Ros2Messages.*).
cmake_minimum_required(VERSION 3.8)
project(roadcast_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Agent.msg"
  "msg/AgentFrame.msg"
  "msg/GraphEdge.msg"
  "msg/TrafficGraph.msg"
  "msg/SpectrumForecast.msg"
  "msg/TrajectoryMode.msg"
  "msg/AgentTrajectory.msg"
  "msg/TrajectoryForecast.msg"
  "msg/AgentBehavior.msg"
  "msg/BehaviorForecast.msg"
  "msg/RejectionCount.msg"
  "msg/EventCount.msg"
  "msg/ServiceStatus.msg"
  "msg/LoadProbe.msg")

ament_export_dependencies(rosidl_default_runtime)
ament_package()
