# python bindings come later
