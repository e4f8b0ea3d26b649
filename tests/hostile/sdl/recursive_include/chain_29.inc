#include "chain_30.inc"
