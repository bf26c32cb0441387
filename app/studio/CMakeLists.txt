# gaitstudio: the desktop studio. The window, document and docks live in the library
# gaitstudio_app (linked by the widget tests too); main.cpp only starts it.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets)
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

add_library(gaitstudio_app STATIC
    project.cpp
    project_document.cpp
    project_actions.cpp
    evolution_dock.cpp
    main_window.cpp
    screenshot.cpp
    file_kind.cpp
    recent_list.cpp
    file_opener.cpp
    campaign_window.cpp
    chart_image.cpp
    help_windows.cpp
    engine_menu.cpp
    ${PROJECT_SOURCE_DIR}/resources/icons/icons.qrc
    ${PROJECT_SOURCE_DIR}/resources/help/help.qrc
)
target_include_directories(gaitstudio_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitstudio_app PUBLIC gs_widgets Qt6::Widgets)

add_executable(gaitstudio main.cpp)
target_link_libraries(gaitstudio PRIVATE gaitstudio_app)
install(TARGETS gaitstudio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
