# renderer
