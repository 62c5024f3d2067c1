"""Syntax: the Lark grammar loader, the typed AST, the tree→AST transformer and the FX printer."""
