# Sourced by the init scripts of the user-mode Linux VM (uml_hil_init.sh,
# uml_loop_init.sh; PID 1, root = host fs, read-only): file systems, the CAN modules,
# can0..can2 as vcan buses, loopback with a multicast route for LCM, and finish().
export PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin
mount -t proc proc /proc
mount -t sysfs sys /sys
# Scratch space on /run, not /tmp: a tmpfs over /tmp would hide the host's /tmp, where a
# clone of the repository (its build, its env.sh) may well live.
mount -t tmpfs tmpfs /run
. "$WALKNET_HIL_ENV"
finish() { echo "UML_HIL_DONE"; halt -f; }
K=/usr/lib/uml/modules/$(uname -r)/kernel
for m in net/can/can.ko net/can/can-raw.ko drivers/net/can/dev/can-dev.ko drivers/net/can/vcan.ko; do
  busybox insmod "$K/$m" || { echo "hil: insmod $m failed"; finish; }
done
for i in 0 1 2; do ip link add dev can$i type vcan && ip link set up can$i; done
ip link set up lo
ip route add 224.0.0.0/4 dev lo
mkdir -p /run/walknet-hil
cd /run/walknet-hil
# Every process of the VM signs and checks its messages with a key made for the run, as a
# real deployment does (docs/security.md); without one, hw_bridge would not enter motor mode.
"$BIN/walknet_keygen" /run/walknet-hil/key 2>/dev/null || { echo "hil: walknet_keygen failed"; finish; }
export WALKNET_KEY_FILE=/run/walknet-hil/key
