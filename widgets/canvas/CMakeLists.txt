target_sources(texsketch_widgets PRIVATE
    CanvasView.h CanvasView.cpp
    RegionItem.h RegionItem.cpp
    Selection.h ToolPreview.h)
