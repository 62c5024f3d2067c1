"""fxc.sema"""
