// render layer: filled in by the renderer work
