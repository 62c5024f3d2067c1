"""fxc.front"""
