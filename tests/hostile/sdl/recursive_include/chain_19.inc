#include "chain_20.inc"
