#include "chain_27.inc"
