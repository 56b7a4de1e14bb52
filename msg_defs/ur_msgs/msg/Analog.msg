# domain values
uint8 CURRENT=0
uint8 VOLTAGE=1

uint8 pin
uint8 domain
float32 state
