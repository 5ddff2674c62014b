# One MiCS-5524 reading. concentration_ppm is NaN whenever status is not STATUS_OK, so a reading
# taken before warm-up or from a faulty sensor is never mistaken for a concentration.

uint8 STATUS_OK=0
uint8 STATUS_WARMING_UP=1       # heater warm-up not over yet
uint8 STATUS_NOT_CALIBRATED=2   # clean-air resistance R0 not known yet
uint8 STATUS_SENSOR_FAULT=3     # voltage at a rail: sensor open or shorted
uint8 STATUS_BAD_INPUT=4        # the source sent something unreadable

std_msgs/Header header
string gas                      # gas the concentration is computed for: ethanol, co, h2, nh3, ch4
float64 sensor_voltage_v        # voltage across the load resistor at the ADC [V]
float64 rs_r0                   # sensor resistance over its clean-air resistance [1]
float64 concentration_ppm       # [ppm]; NaN unless status == STATUS_OK
bool warmed_up                  # heater warm-up period over
uint8 status
