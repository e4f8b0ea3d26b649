#include "chain_26.inc"
