# .tsk reading and writing: TskJson (model <-> project.json), ZipArchive (the
# container over libzip, with its limits), TskFile (the format's rules that
# span both).
target_sources(texsketch_document PRIVATE
    ProjectFile.h
    ImageFileReader.h ImageFileReader.cpp
    TskFile.h TskFile.cpp
    TskJson.h TskJson.cpp
    ZipArchive.h ZipArchive.cpp)
