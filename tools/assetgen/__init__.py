"""The pieces of tools/make_assets.py, by what they make (its docstring lists them)."""
