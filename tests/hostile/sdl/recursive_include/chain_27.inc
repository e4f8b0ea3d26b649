#include "chain_28.inc"
