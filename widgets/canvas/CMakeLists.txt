target_sources(texsketch_widgets PRIVATE
    CanvasView.h CanvasView.cpp
    RegionItem.h RegionItem.cpp
    SelectionModel.h SelectionModel.cpp
    SubregionMask.h SubregionMask.cpp
    Selection.h ToolPreview.h)
