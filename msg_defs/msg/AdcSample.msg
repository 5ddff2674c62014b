# One analog sample that a device streams to the host, e.g. the gas sensor's divider voltage measured by
# the untethered board's ADC. driver_node publishes these as `adc`; gas_sensor_node (source=board) reads them.

std_msgs/Header header          # stamp: when the host received the sample
uint8 channel                   # ADC channel on the device
uint32 raw                      # ADC counts as sent by the device
float64 voltage_v               # raw converted with the device's reference and resolution [V]
