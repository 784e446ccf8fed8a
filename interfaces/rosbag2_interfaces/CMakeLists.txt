cmake_minimum_required(VERSION 3.16)
project(rosbag2_interfaces CXX)
find_package(afford_cmake REQUIRED)
afford_interfaces(IDLS srv/Pause.idl srv/Resume.idl srv/TogglePaused.idl srv/IsPaused.idl
                       srv/PlayNext.idl srv/Burst.idl srv/SetRate.idl srv/GetRate.idl srv/Seek.idl
                       srv/Snapshot.idl
                  DEPENDS builtin_interfaces)
