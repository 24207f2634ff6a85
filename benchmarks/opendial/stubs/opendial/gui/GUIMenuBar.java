// kille's stand-in for OpenDial's GUI menu bar.
package opendial.gui;

public class GUIMenuBar {

	public void update() {
	}
}
