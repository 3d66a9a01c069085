modjscc_add_library(core
  SOURCES src/normal.cpp src/encoder.cpp src/setting.cpp src/closed_forms.cpp src/invalid_parameter.cpp
          src/riccati.cpp src/control_cost.cpp
  DEPENDS Boost::headers)
