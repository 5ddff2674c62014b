# What to put on the robot's electrodes. The controller publishes it as `drive_command`; the driver
# publishes what it actually applies, after its safety gate, as `actuation`.

string WAVEFORM_SQUARE=square   # the paper's experiments and the untethered board
string WAVEFORM_SINE=sine       # the paper's simulations

std_msgs/Header header
float64 ac_amplitude_vpp        # AC drive across the PVDF body, peak to peak [V]
float64 frequency_hz            # AC drive frequency [Hz]
float64 bias_v                  # DC footpad bias [V]: < 0 turns left (counterclockwise), > 0 right
string waveform                 # WAVEFORM_SQUARE or WAVEFORM_SINE
bool enable                     # false: high voltage off, whatever the other fields say
