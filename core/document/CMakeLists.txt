# texsketch_document: the document layer. Qt Core and Gui, never Widgets.
add_library(texsketch_document STATIC)
target_include_directories(texsketch_document PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(texsketch_document
    PUBLIC texsketch_core Qt6::Core Qt6::Gui
    PRIVATE libzip::zip)
set_target_properties(texsketch_document PROPERTIES AUTOMOC ON)

target_sources(texsketch_document PRIVATE
    ChangeEvent.h
    ErrorText.h
    Document.h Document.cpp
    QImageConversion.h QImageConversion.cpp)

add_subdirectory(io)
add_subdirectory(commands)
foreach(part export worker)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
        add_subdirectory(${part})
    endif()
endforeach()
