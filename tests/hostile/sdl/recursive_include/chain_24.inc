#include "chain_25.inc"
