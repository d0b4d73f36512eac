target_sources(texsketch_document PRIVATE
    DocumentPipeline.h DocumentPipeline.cpp
    ProjectOutputs.h ProjectOutputs.cpp
    ExportJob.h ExportJob.cpp
    RegionLocator.h RegionLocator.cpp)
