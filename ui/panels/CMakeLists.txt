# ui/panels: ImGui panels (owned by the panels work)
