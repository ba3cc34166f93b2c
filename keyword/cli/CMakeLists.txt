add_executable(deck deck_main.cpp)
target_link_libraries(deck PRIVATE keyword CLI11::CLI11 nlohmann_json::nlohmann_json project_version)
install(TARGETS deck)
