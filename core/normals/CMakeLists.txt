target_sources(texsketch_core PRIVATE NormalField.h)
