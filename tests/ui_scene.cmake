# tests of ui/scene
