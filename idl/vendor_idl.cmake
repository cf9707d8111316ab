# Writes idl/roadcast.idl in ROS 2's DDS layout, for the IDL compilers of other vendors.
#   cmake -DIN=idl/roadcast.idl -DOUT=share/roadcast/idl/roadcast.idl -P vendor_idl.cmake
# fastddsgen -typeros2 registers struct roadcast_msgs::msg::X under ROS 2's name,
# roadcast_msgs::msg::dds_::X_. A compiler that takes a type's name from its modules (Cyclone's
# idlc, RTI's rtiddsgen, OpenDDS's opendds_idl) needs that name in the file: each struct X becomes
# X_ inside a further module dds_. The fields, and so the bytes on the wire, are the same.
if(NOT DEFINED IN OR NOT DEFINED OUT)
  message(FATAL_ERROR "usage: cmake -DIN=roadcast.idl -DOUT=vendor.idl -P vendor_idl.cmake")
endif()
file(READ ${IN} idl)
string(REGEX MATCHALL "struct [A-Za-z]+ {" structs "${idl}")
if(NOT structs)
  message(FATAL_ERROR "${IN}: no struct found")
endif()
foreach(s IN LISTS structs)
  string(REGEX REPLACE "struct ([A-Za-z]+) {" "\\1" name "${s}")
  string(REPLACE "struct ${name} {" "struct ${name}_ {" idl "${idl}")
  string(REPLACE "sequence<${name}>" "sequence<${name}_>" idl "${idl}")
endforeach()
foreach(marker "module msg {" "};  // module msg")
  string(FIND "${idl}" "${marker}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${IN}: no \"${marker}\" line, which the layout is written around")
  endif()
endforeach()
string(REPLACE "module msg {" "module msg { module dds_ {" idl "${idl}")
string(REPLACE "};  // module msg" "}; };  // module msg" idl "${idl}")
cmake_path(GET IN FILENAME source)
file(WRITE ${OUT} "// Made from RoadCast's idl/${source} at build time, in ROS 2's DDS layout (struct X as X_ in a
// module dds_): the type names other vendors' IDL compilers must register to match RoadCast's
// topics. Build a reader from this file; do not edit it. Subscribing: docs/topics.md.

${idl}")
