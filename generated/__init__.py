# GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive
"""Generated constitutive-relation modules, one per model."""

MODELS = ('paper', 'maclaurin5', 'maclaurin6', 'maclaurin8', 'series_r2', 'series_r4_linear_asin', 'series_r4', 'series_r6', 'series_r8', 'exact', 'printed', 'exact_flux')
#: the approximation ladder from the report's method to the exact model
LADDER = ('paper', 'maclaurin5', 'maclaurin6', 'maclaurin8', 'series_r2', 'series_r4_linear_asin', 'series_r4', 'series_r6', 'series_r8', 'exact')
#: Walton's contact law with mu, B, K at run time (alpha integrals for roughdisks.friction)
CONTACT = ('walton', 'walton_flux', 'maxwell', 'maxwell_flux', 'maxwell_walton', 'maxwell_walton_flux')
