#include "chain_19.inc"
