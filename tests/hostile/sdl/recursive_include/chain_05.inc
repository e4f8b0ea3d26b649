#include "chain_06.inc"
