#include "chain_22.inc"
