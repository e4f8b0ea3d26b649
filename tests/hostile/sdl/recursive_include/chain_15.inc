#include "chain_16.inc"
