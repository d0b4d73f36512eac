target_sources(texsketch_core PRIVATE
    NormalField.h
    NormalEnergy.h NormalEnergy.cpp
    NormalSystem.h NormalSystem.cpp
    NormalSolver.h NormalSolver.cpp
    RegionConstraints.h RegionConstraints.cpp)
