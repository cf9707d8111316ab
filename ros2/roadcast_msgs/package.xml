<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>roadcast_msgs</name>
  <version>0.1.0</version>
  <description>RoadCast's topic types as ROS 2 messages: agents, traffic graphs, spectrum, trajectory and behavior forecasts, service status. Field for field the IDL RoadCast publishes (idl/roadcast.idl), so a ROS 2 node reads RoadCast's topics run with ROADCAST_TOPIC_NAMING=ros2.</description>
  <maintainer email="roadcast@example.invalid">RoadCast</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
