target_sources(texsketch_widgets PRIVATE
    AbstractTool.h AbstractTool.cpp
    ToolEnvironment.h ToolEnvironment.cpp
    ToolGeometry.h ToolGeometry.cpp
    ToolIcons.h ToolIcons.cpp
    PolylineInput.h PolylineInput.cpp
    DrawingTools.h DrawingTools.cpp
    SelectTool.h SelectTool.cpp)
