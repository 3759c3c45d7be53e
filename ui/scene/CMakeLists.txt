# ui/scene: the 3D view (owned by the scene renderer work)
