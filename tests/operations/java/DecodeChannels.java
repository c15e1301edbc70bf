// Decodes every channel on an LCM URL the way lcm-spy does: the message's first 8 bytes
// are its type fingerprint, looked up in lcm-spy's own LCMTypeDatabase (the classes on the
// classpath, i.e. the built walknet_lcmtypes.jar). Prints the first message of each
// channel as  CHANNEL <tab> TYPE <tab> field=value;field=value...  and, at the end, the
// channels it could not decode as  UNDECODED <tab> CHANNEL. Used by
// tests/operations/java_decode_test.cpp.
//
// Usage: java -cp lcm.jar:walknet_lcmtypes.jar:<this dir> DecodeChannels URL SECONDS
import java.io.DataInput;
import java.lang.reflect.Field;
import java.lang.reflect.Modifier;
import java.util.Arrays;
import java.util.Map;
import java.util.TreeMap;
import java.util.TreeSet;

import lcm.lcm.LCM;
import lcm.lcm.LCMDataInputStream;
import lcm.lcm.LCMSubscriber;
import lcm.spy.LCMTypeDatabase;

public class DecodeChannels implements LCMSubscriber {
    private final LCMTypeDatabase types = new LCMTypeDatabase();
    private final Map<String, String> firstByChannel = new TreeMap<>();
    private final TreeSet<String> undecoded = new TreeSet<>();

    public synchronized void messageReceived(LCM lcm, String channel, LCMDataInputStream ins) {
        if (firstByChannel.containsKey(channel)) return;
        try {
            long fingerprint = ins.readLong();
            ins.reset();
            Class<?> cls = types.getClassByFingerprint(fingerprint);
            if (cls == null) {
                undecoded.add(channel);
                return;
            }
            Object msg = cls.getConstructor(DataInput.class).newInstance(ins);
            StringBuilder fields = new StringBuilder();
            for (Field f : cls.getFields()) {
                if (Modifier.isStatic(f.getModifiers())) continue;
                if (fields.length() > 0) fields.append(';');
                fields.append(f.getName()).append('=').append(text(f.get(msg)));
            }
            firstByChannel.put(channel, cls.getName() + "\t" + fields);
            undecoded.remove(channel);
        } catch (Exception e) {
            undecoded.add(channel + " (" + e + ")");
        }
    }

    private static String text(Object v) {
        if (v instanceof double[]) return Arrays.toString((double[]) v);
        if (v instanceof float[]) return Arrays.toString((float[]) v);
        if (v instanceof long[]) return Arrays.toString((long[]) v);
        if (v instanceof int[]) return Arrays.toString((int[]) v);
        if (v instanceof byte[]) return Arrays.toString((byte[]) v);
        if (v instanceof boolean[]) return Arrays.toString((boolean[]) v);
        return String.valueOf(v);
    }

    public static void main(String[] args) throws Exception {
        if (args.length != 2) {
            System.err.println("usage: DecodeChannels LCM_URL SECONDS");
            System.exit(2);
        }
        LCM lcm = new LCM(args[0]);
        DecodeChannels decoder = new DecodeChannels();
        lcm.subscribeAll(decoder);
        System.out.println("LISTENING");
        System.out.flush();
        Thread.sleep((long) (Double.parseDouble(args[1]) * 1000));
        lcm.close();
        synchronized (decoder) {
            for (Map.Entry<String, String> e : decoder.firstByChannel.entrySet())
                System.out.println(e.getKey() + "\t" + e.getValue());
            for (String c : decoder.undecoded) System.out.println("UNDECODED\t" + c);
        }
        System.exit(0);
    }
}
