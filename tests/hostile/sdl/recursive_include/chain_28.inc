#include "chain_29.inc"
