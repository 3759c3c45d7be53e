# tests of ui/panels: plot geometry against the analyses, panel windows by name, determinism,
# figures written as PNGs for a look
omnicaster_test(test_panels SOURCES test_panels.cpp
  LIBS omnicaster_ui_panels omnicaster_platform)
