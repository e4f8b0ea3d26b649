#include "chain_03.inc"
