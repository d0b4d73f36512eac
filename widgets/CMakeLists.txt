# texsketch_widgets: the views. They observe a Document and push commands on
# its undo stack; they never hold the truth.
add_library(texsketch_widgets STATIC)
target_include_directories(texsketch_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(texsketch_widgets PUBLIC texsketch_document Qt6::Widgets)
set_target_properties(texsketch_widgets PROPERTIES AUTOMOC ON)

foreach(part canvas panels palette tools display textures)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
        add_subdirectory(${part})
    endif()
endforeach()
