// Whether lcm-spy would decode each named mmc type: its type database (lcm.spy.LCMTypeDatabase,
// which scans the class path as lcm-spy does at start) looked up by the fingerprint lcm-spy
// reads off every message. Prints "found NAME" or "missing NAME" per type; exit 1 if one is
// missing. Run as a single-file program: java -cp lcm.jar:mmc_lcmtypes.jar SpyTypes.java NAME...

import lcm.spy.LCMTypeDatabase;

public class SpyTypes {
  public static void main(String[] args) throws Exception {
    LCMTypeDatabase database = new LCMTypeDatabase();
    int missing = 0;
    for (String name : args) {
      Class<?> type = Class.forName("mmc." + name);
      long fingerprint = type.getField("LCM_FINGERPRINT").getLong(null);
      boolean found = type.equals(database.getClassByFingerprint(fingerprint));
      System.out.println((found ? "found " : "missing ") + name);
      if (!found) missing++;
    }
    System.exit(missing == 0 ? 0 : 1);
  }
}
