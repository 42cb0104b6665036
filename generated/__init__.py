# GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive
"""Generated constitutive-relation modules, one per model."""

MODELS = ('paper',)
