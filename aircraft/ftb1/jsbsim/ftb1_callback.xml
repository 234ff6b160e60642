<?xml version="1.0"?>
<fdm_config name="ftb1_callback" version="2.0" release="ALPHA">
  <fileheader>
    <author>aerosim (generated; do not edit)</author>
    <version>aerosim 0.1.0</version>
    <description>CIRA FTB1 unpowered winged slender re-entry test bed (DTFT1 configuration): structured aerodynamic model, callback mode</description>
  </fileheader>
  <metrics>
    <wingarea unit="FT2">38.750077500155</wingarea>
    <wingspan unit="FT">11.811023622047244</wingspan>
    <chord unit="FT">26.246719160104984</chord>
    <htailarea unit="FT2">0.0</htailarea>
    <vtailarea unit="FT2">0.0</vtailarea>
    <htailarm unit="FT">0.0</htailarm>
    <vtailarm unit="FT">0.0</vtailarm>
    <location unit="IN" name="AERORP">
      <x>196.8503937007874</x>
      <y>0.0</y>
      <z>0.0</z>
    </location>
    <location unit="IN" name="VRP">
      <x>196.8503937007874</x>
      <y>0.0</y>
      <z>0.0</z>
    </location>
  </metrics>
  <mass_balance negated_crossproduct_inertia="true">
    <ixx unit="SLUG*FT2">221.2686447831796</ixx>
    <iyy unit="SLUG*FT2">4425.372895663592</iyy>
    <izz unit="SLUG*FT2">4425.372895663592</izz>
    <ixz unit="SLUG*FT2">-73.75621492772655</ixz>
    <emptywt unit="LBS">2755.7782773109698</emptywt>
    <location unit="IN" name="CG">
      <x>196.8503937007874</x>
      <y>0.0</y>
      <z>0.0</z>
    </location>
  </mass_balance>
  <ground_reactions />
  <external_reactions>
    <force name="aerosim_force" frame="BODY">
      <location unit="IN">
        <x>196.8503937007874</x>
        <y>0.0</y>
        <z>0.0</z>
      </location>
      <direction>
        <x>1.0</x>
        <y>0.0</y>
        <z>0.0</z>
      </direction>
    </force>
    <moment name="aerosim_moment" frame="BODY">
      <direction>
        <x>1.0</x>
        <y>0.0</y>
        <z>0.0</z>
      </direction>
    </moment>
  </external_reactions>
  <flight_control name="aerosim surfaces">
    <property value="0.0">aerosim/fcs-execute</property>
    <property value="0.0">aerosim/surfaces/elevon_left-cmd-rad</property>
    <property value="0.0">aerosim/surfaces/elevon_left-pos-rad</property>
    <property value="0.0">aerosim/surfaces/elevon_right-cmd-rad</property>
    <property value="0.0">aerosim/surfaces/elevon_right-pos-rad</property>
    <property value="0.0">aerosim/surfaces/rudder-cmd-rad</property>
    <property value="0.0">aerosim/surfaces/rudder-pos-rad</property>
    <channel name="surfaces" execute="aerosim/fcs-execute">
      <actuator name="elevon_left-actuator">
        <input>aerosim/surfaces/elevon_left-cmd-rad</input>
        <lag>20.0</lag>
        <rate_limit>1.7453292519943295</rate_limit>
        <clipto>
          <min>-0.4363323129985824</min>
          <max>0.4363323129985824</max>
        </clipto>
        <output>aerosim/surfaces/elevon_left-pos-rad</output>
      </actuator>
      <actuator name="elevon_right-actuator">
        <input>aerosim/surfaces/elevon_right-cmd-rad</input>
        <lag>20.0</lag>
        <rate_limit>1.7453292519943295</rate_limit>
        <clipto>
          <min>-0.4363323129985824</min>
          <max>0.4363323129985824</max>
        </clipto>
        <output>aerosim/surfaces/elevon_right-pos-rad</output>
      </actuator>
      <actuator name="rudder-actuator">
        <input>aerosim/surfaces/rudder-cmd-rad</input>
        <lag>20.0</lag>
        <rate_limit>1.7453292519943295</rate_limit>
        <clipto>
          <min>-0.3490658503988659</min>
          <max>0.3490658503988659</max>
        </clipto>
        <output>aerosim/surfaces/rudder-pos-rad</output>
      </actuator>
    </channel>
  </flight_control>
  <aerodynamics>
    <property value="0.0">aerosim/coeff/CD</property>
    <property value="0.0">aerosim/coeff/CS</property>
    <property value="0.0">aerosim/coeff/CL</property>
    <property value="0.0">aerosim/coeff/Cl</property>
    <property value="0.0">aerosim/coeff/Cm</property>
    <property value="0.0">aerosim/coeff/Cn</property>
    <function name="aerosim/state/l-over-v">
      <quotient>
        <value>26.246719160104984</value>
        <max>
          <property>velocities/vt-fps</property>
          <value>1e-06</value>
        </max>
      </quotient>
    </function>
    <function name="aerosim/state/p-hat">
      <product>
        <property>velocities/p-aero-rad_sec</property>
        <property>aerosim/state/l-over-v</property>
      </product>
    </function>
    <function name="aerosim/state/q-hat">
      <product>
        <property>velocities/q-aero-rad_sec</property>
        <property>aerosim/state/l-over-v</property>
      </product>
    </function>
    <function name="aerosim/state/r-hat">
      <product>
        <property>velocities/r-aero-rad_sec</property>
        <property>aerosim/state/l-over-v</property>
      </product>
    </function>
    <function name="aerosim/state/alphadot-hat">
      <product>
        <property>aero/alphadot-rad_sec</property>
        <property>aerosim/state/l-over-v</property>
      </product>
    </function>
    <function name="aerosim/state/betadot-hat">
      <product>
        <property>aero/betadot-rad_sec</property>
        <property>aerosim/state/l-over-v</property>
      </product>
    </function>
    <function name="aerosim/controls/de-rad">
      <description>mixing of de (vehicle.toml [controls.de])</description>
      <sum>
        <product>
          <value>0.5</value>
          <property>aerosim/surfaces/elevon_left-pos-rad</property>
        </product>
        <product>
          <value>0.5</value>
          <property>aerosim/surfaces/elevon_right-pos-rad</property>
        </product>
      </sum>
    </function>
    <function name="aerosim/controls/da-rad">
      <description>mixing of da (vehicle.toml [controls.da])</description>
      <sum>
        <product>
          <value>-0.5</value>
          <property>aerosim/surfaces/elevon_left-pos-rad</property>
        </product>
        <product>
          <value>0.5</value>
          <property>aerosim/surfaces/elevon_right-pos-rad</property>
        </product>
      </sum>
    </function>
    <function name="aerosim/controls/dr-rad">
      <description>mixing of dr (vehicle.toml [controls.dr])</description>
      <product>
        <value>1.0</value>
        <property>aerosim/surfaces/rudder-pos-rad</property>
      </product>
    </function>
    <axis name="DRAG">
      <function name="aero/drag-aerosim">
        <description>DRAG from CD</description>
        <product>
          <property>aero/qbar-psf</property>
          <value>38.750077500155</value>
          <property>aerosim/coeff/CD</property>
        </product>
      </function>
    </axis>
    <axis name="SIDE">
      <function name="aero/side-aerosim">
        <description>SIDE from CS (JSBSim SIDE positive right = -C_S of Eq. 9)</description>
        <product>
          <property>aero/qbar-psf</property>
          <value>-38.750077500155</value>
          <property>aerosim/coeff/CS</property>
        </product>
      </function>
    </axis>
    <axis name="LIFT">
      <function name="aero/lift-aerosim">
        <description>LIFT from CL</description>
        <product>
          <property>aero/qbar-psf</property>
          <value>38.750077500155</value>
          <property>aerosim/coeff/CL</property>
        </product>
      </function>
    </axis>
    <axis name="ROLL">
      <function name="aero/roll-aerosim">
        <description>ROLL from Cl</description>
        <product>
          <property>aero/qbar-psf</property>
          <value>1017.0624015788713</value>
          <property>aerosim/coeff/Cl</property>
        </product>
      </function>
    </axis>
    <axis name="PITCH">
      <function name="aero/pitch-aerosim">
        <description>PITCH from Cm</description>
        <product>
          <property>aero/qbar-psf</property>
          <value>1017.0624015788713</value>
          <property>aerosim/coeff/Cm</property>
        </product>
      </function>
    </axis>
    <axis name="YAW">
      <function name="aero/yaw-aerosim">
        <description>YAW from Cn</description>
        <product>
          <property>aero/qbar-psf</property>
          <value>1017.0624015788713</value>
          <property>aerosim/coeff/Cn</property>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
