# Rewrites one ROS 2 IDL (module pkg { module msg { struct T {...}; }; };) into the layout
# rmw_cyclonedds gives ROS types on the wire: module pkg { module msg { module dds_ {
# struct T_ {...}; }; }; };, so that Cyclone's idlc names the type pkg::msg::dds_::T_, as
# fastddsgen -typeros2 does for us. References to other ROS types (pkg::msg::U) become
# pkg::msg::dds_::U_ and includes point at the rewritten copies.
#   cmake -DIN=<ros idl> -DOUT=<cyclone idl> -P cyclone_idl.cmake
file(READ "${IN}" text)
# Constant modules (module T_Constants { const ...; };) are the C++ side's: Cyclone's structs do
# not need them, and their closing brace would take the added module's place below.
string(REGEX REPLACE "module [A-Za-z0-9_]+_Constants[ \t\n]*{[^}]*};" "" text "${text}")
# Escaped identifiers (_String, because "String" clashes in IDL) lose the underscore.
string(REGEX REPLACE "struct[ \t]+_?([A-Za-z0-9_]+)[ \t]*{" "module dds_ { struct \\1_ {" text "${text}")
string(REGEX REPLACE "([a-z0-9_]+)::(msg|srv)::([A-Za-z0-9_]+)" "\\1::\\2::dds_::\\3_" text "${text}")
# Close the added module after each struct's closing brace: structs end with "};" at two levels
# of indentation in our IDL files ("    };").
string(REGEX REPLACE "\n    };" "\n    }; };" text "${text}")
string(REGEX REPLACE "#include \"([a-z0-9_]+)/(msg|srv)/([A-Za-z0-9_]+).idl\"" "#include \"cyclone/\\1/\\2/\\3.idl\"" text "${text}")
# Include guards of the ROS file would collide with nothing here, but keep them unique anyway.
string(REGEX REPLACE "(__[A-Z]+_IDL)" "\\1_CYCLONE" text "${text}")
file(WRITE "${OUT}" "// Generated from ${IN} by cyclone_idl.cmake: do not edit.\n${text}")
