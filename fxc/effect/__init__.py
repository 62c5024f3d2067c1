"""fxc.effect"""
