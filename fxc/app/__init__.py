"""fxc.app"""
