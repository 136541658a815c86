// Runs the ESP32 application's setup() and a few loop() passes on the host stand-ins: with no
// sensor answering, it must come up, stay disarmed and keep looping (exit code 0).
void setup();
void loop();

int main() {
  setup();
  for (int i = 0; i < 100; ++i) loop();
  return 0;
}
