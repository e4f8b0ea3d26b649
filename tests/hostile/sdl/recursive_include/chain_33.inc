#include "chain_34.inc"
