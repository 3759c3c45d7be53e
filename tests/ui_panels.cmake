# tests of ui/panels
