phong_add_module(report
  SOURCES lighting_report.cpp explain_report.cpp breakdown_text.cpp interpolation_report.cpp
  DEPENDS phong::math phong::lighting phong::frontend
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json
  TESTS report_test.cpp)
if(TARGET phong_report_tests)
  target_link_libraries(phong_report_tests PRIVATE nlohmann_json::nlohmann_json)
endif()
