<?xml version="1.0"?>
<fdm_config name="ftb1" version="2.0" release="ALPHA">
  <fileheader>
    <author>aerosim (generated; do not edit)</author>
    <version>aerosim 0.1.0</version>
    <description>CIRA FTB1 unpowered winged slender re-entry test bed (DTFT1 configuration): structured aerodynamic model, analytic mode, parameter set 'FTB1 preflight (fit to the database)'</description>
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
    <property value="0.0">aerosim/plain/state/l-over-v</property>
    <property value="0.0">aerosim/plain/state/p-hat</property>
    <property value="0.0">aerosim/plain/state/q-hat</property>
    <property value="0.0">aerosim/plain/state/r-hat</property>
    <property value="0.0">aerosim/plain/state/alphadot-hat</property>
    <property value="0.0">aerosim/plain/state/betadot-hat</property>
    <property value="0.0">aerosim/plain/controls/de-rad</property>
    <property value="0.0">aerosim/plain/controls/da-rad</property>
    <property value="0.0">aerosim/plain/controls/dr-rad</property>
    <property value="0.0">aerosim/plain/basis/cos-alpha</property>
    <property value="0.0">aerosim/plain/basis/sin-alpha</property>
    <property value="0.0">aerosim/plain/basis/cos-beta</property>
    <property value="0.0">aerosim/plain/basis/sin-beta</property>
    <property value="0.0">aerosim/plain/basis/cacb</property>
    <property value="0.0">aerosim/plain/basis/sacb</property>
    <property value="0.0">aerosim/plain/basis/casb</property>
    <property value="0.0">aerosim/plain/basis/sasb</property>
    <property value="0.0">aerosim/plain/basis/uu</property>
    <property value="0.0">aerosim/plain/basis/uw</property>
    <property value="0.0">aerosim/plain/basis/ww</property>
    <property value="0.0">aerosim/plain/basis/vv</property>
    <property value="0.0">aerosim/plain/basis/uq</property>
    <property value="0.0">aerosim/plain/basis/wq</property>
    <property value="0.0">aerosim/plain/basis/uv</property>
    <property value="0.0">aerosim/plain/basis/vw</property>
    <property value="0.0">aerosim/plain/basis/up</property>
    <property value="0.0">aerosim/plain/basis/ur</property>
    <property value="0.0">aerosim/plain/basis/wp</property>
    <property value="0.0">aerosim/plain/basis/wr</property>
    <property value="0.0">aerosim/plain/basis/A2</property>
    <property value="0.0">aerosim/plain/basis/de_alpha</property>
    <property value="0.0">aerosim/plain/basis/de3</property>
    <property value="0.0">aerosim/plain/basis/da2</property>
    <property value="0.0">aerosim/plain/basis/dr_alpha</property>
    <property value="0.0">aerosim/plain/basis/dr_absdr</property>
    <property value="0.0">aerosim/plain/mach/lnmach0</property>
    <property value="0.0">aerosim/plain/mach/omx0</property>
    <property value="0.0">aerosim/plain/mach/m2_0</property>
    <property value="0.0">aerosim/plain/mach/m3_0</property>
    <property value="0.0">aerosim/plain/mach/omx1</property>
    <property value="0.0">aerosim/plain/mach/omx2</property>
    <property value="0.0">aerosim/plain/mach/omx3</property>
    <property value="0.0">aerosim/plain/mach/omx4</property>
    <property value="0.0">aerosim/plain/mach/omx5</property>
    <property value="0.0">aerosim/plain/mach/omx6</property>
    <property value="0.0">aerosim/plain/mach/omx7</property>
    <property value="0.0">aerosim/plain/mach/omx8</property>
    <property value="0.0">aerosim/plain/mach/omx9</property>
    <property value="0.0">aerosim/plain/mach/pow22</property>
    <property value="0.0">aerosim/plain/mach/omx10</property>
    <property value="0.0">aerosim/plain/mach/omx11</property>
    <property value="0.0">aerosim/plain/mach/omx12</property>
    <property value="0.0">aerosim/plain/mach/omx13</property>
    <property value="0.0">aerosim/plain/mach/omx14</property>
    <property value="0.0">aerosim/plain/mach/omx15</property>
    <property value="0.0">aerosim/plain/mach/omx16</property>
    <property value="0.0">aerosim/plain/mach/omx17</property>
    <property value="0.0">aerosim/plain/mach/omx18</property>
    <property value="0.0">aerosim/plain/mach/hsub0</property>
    <property value="0.0">aerosim/plain/mach/hsup0</property>
    <property value="0.0">aerosim/plain/mach/omx19</property>
    <property value="0.0">aerosim/plain/mach/omx20</property>
    <property value="0.0">aerosim/plain/mach/omx21</property>
    <property value="0.0">aerosim/plain/mach/omx22</property>
    <property value="0.0">aerosim/plain/mach/omx23</property>
    <property value="0.0">aerosim/plain/mach/hsub1</property>
    <property value="0.0">aerosim/plain/mach/hsup1</property>
    <property value="0.0">aerosim/plain/mach/omx24</property>
    <property value="0.0">aerosim/plain/mach/omx25</property>
    <property value="0.0">aerosim/plain/mach/omx26</property>
    <property value="0.0">aerosim/plain/mach/omx27</property>
    <property value="0.0">aerosim/plain/mach/omx28</property>
    <property value="0.0">aerosim/plain/mach/omx29</property>
    <property value="0.0">aerosim/plain/mach/omx30</property>
    <property value="0.0">aerosim/plain/mach/omx31</property>
    <property value="0.0">aerosim/plain/mach/omx32</property>
    <property value="0.0">aerosim/plain/mach/omx33</property>
    <property value="0.0">aerosim/plain/mach/omx34</property>
    <property value="0.0">aerosim/plain/mach/omx35</property>
    <property value="0.0">aerosim/plain/mach/omx36</property>
    <property value="0.0">aerosim/plain/mach/omx37</property>
    <property value="0.0">aerosim/plain/mach/omx38</property>
    <property value="0.0">aerosim/plain/mach/omx39</property>
    <property value="0.0">aerosim/plain/mach/omx40</property>
    <property value="0.0">aerosim/plain/mach/hsub2</property>
    <property value="0.0">aerosim/plain/mach/hsub3</property>
    <property value="0.0">aerosim/plain/mach/hsub4</property>
    <property value="0.0">aerosim/plain/mach/hsub5</property>
    <property value="0.0">aerosim/plain/mach/hsub6</property>
    <property value="0.0">aerosim/plain/mach/hsub7</property>
    <property value="0.0">aerosim/plain/mach/hsub8</property>
    <property value="0.0">aerosim/plain/mach/hsub9</property>
    <property value="0.0">aerosim/plain/mach/hsub10</property>
    <function name="aerosim/state/l-over-v" copyto="aerosim/plain/state/l-over-v">
      <quotient>
        <value>26.246719160104984</value>
        <max>
          <property>velocities/vt-fps</property>
          <value>1e-06</value>
        </max>
      </quotient>
    </function>
    <function name="aerosim/state/p-hat" copyto="aerosim/plain/state/p-hat">
      <product>
        <property>velocities/p-aero-rad_sec</property>
        <property>aerosim/plain/state/l-over-v</property>
      </product>
    </function>
    <function name="aerosim/state/q-hat" copyto="aerosim/plain/state/q-hat">
      <product>
        <property>velocities/q-aero-rad_sec</property>
        <property>aerosim/plain/state/l-over-v</property>
      </product>
    </function>
    <function name="aerosim/state/r-hat" copyto="aerosim/plain/state/r-hat">
      <product>
        <property>velocities/r-aero-rad_sec</property>
        <property>aerosim/plain/state/l-over-v</property>
      </product>
    </function>
    <function name="aerosim/state/alphadot-hat" copyto="aerosim/plain/state/alphadot-hat">
      <product>
        <property>aero/alphadot-rad_sec</property>
        <property>aerosim/plain/state/l-over-v</property>
      </product>
    </function>
    <function name="aerosim/state/betadot-hat" copyto="aerosim/plain/state/betadot-hat">
      <product>
        <property>aero/betadot-rad_sec</property>
        <property>aerosim/plain/state/l-over-v</property>
      </product>
    </function>
    <function name="aerosim/controls/de-rad" copyto="aerosim/plain/controls/de-rad">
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
    <function name="aerosim/controls/da-rad" copyto="aerosim/plain/controls/da-rad">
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
    <function name="aerosim/controls/dr-rad" copyto="aerosim/plain/controls/dr-rad">
      <description>mixing of dr (vehicle.toml [controls.dr])</description>
      <product>
        <value>1.0</value>
        <property>aerosim/surfaces/rudder-pos-rad</property>
      </product>
    </function>
    <function name="aerosim/basis/cos-alpha" copyto="aerosim/plain/basis/cos-alpha">
      <cos>
        <property>aero/alpha-rad</property>
      </cos>
    </function>
    <function name="aerosim/basis/sin-alpha" copyto="aerosim/plain/basis/sin-alpha">
      <sin>
        <property>aero/alpha-rad</property>
      </sin>
    </function>
    <function name="aerosim/basis/cos-beta" copyto="aerosim/plain/basis/cos-beta">
      <cos>
        <property>aero/beta-rad</property>
      </cos>
    </function>
    <function name="aerosim/basis/sin-beta" copyto="aerosim/plain/basis/sin-beta">
      <sin>
        <property>aero/beta-rad</property>
      </sin>
    </function>
    <function name="aerosim/basis/cacb" copyto="aerosim/plain/basis/cacb">
      <product>
        <property>aerosim/plain/basis/cos-alpha</property>
        <property>aerosim/plain/basis/cos-beta</property>
      </product>
    </function>
    <function name="aerosim/basis/sacb" copyto="aerosim/plain/basis/sacb">
      <product>
        <property>aerosim/plain/basis/sin-alpha</property>
        <property>aerosim/plain/basis/cos-beta</property>
      </product>
    </function>
    <function name="aerosim/basis/casb" copyto="aerosim/plain/basis/casb">
      <product>
        <property>aerosim/plain/basis/cos-alpha</property>
        <property>aerosim/plain/basis/sin-beta</property>
      </product>
    </function>
    <function name="aerosim/basis/sasb" copyto="aerosim/plain/basis/sasb">
      <product>
        <property>aerosim/plain/basis/sin-alpha</property>
        <property>aerosim/plain/basis/sin-beta</property>
      </product>
    </function>
    <function name="aerosim/basis/uu" copyto="aerosim/plain/basis/uu">
      <product>
        <property>aerosim/plain/basis/cacb</property>
        <property>aerosim/plain/basis/cacb</property>
      </product>
    </function>
    <function name="aerosim/basis/uw" copyto="aerosim/plain/basis/uw">
      <product>
        <property>aerosim/plain/basis/cacb</property>
        <property>aerosim/plain/basis/sacb</property>
      </product>
    </function>
    <function name="aerosim/basis/ww" copyto="aerosim/plain/basis/ww">
      <product>
        <property>aerosim/plain/basis/sacb</property>
        <property>aerosim/plain/basis/sacb</property>
      </product>
    </function>
    <function name="aerosim/basis/vv" copyto="aerosim/plain/basis/vv">
      <product>
        <property>aerosim/plain/basis/sin-beta</property>
        <property>aerosim/plain/basis/sin-beta</property>
      </product>
    </function>
    <function name="aerosim/basis/uq" copyto="aerosim/plain/basis/uq">
      <product>
        <property>aerosim/plain/basis/cacb</property>
        <property>aerosim/plain/state/q-hat</property>
      </product>
    </function>
    <function name="aerosim/basis/wq" copyto="aerosim/plain/basis/wq">
      <product>
        <property>aerosim/plain/basis/sacb</property>
        <property>aerosim/plain/state/q-hat</property>
      </product>
    </function>
    <function name="aerosim/basis/uv" copyto="aerosim/plain/basis/uv">
      <product>
        <property>aerosim/plain/basis/casb</property>
        <property>aerosim/plain/basis/cos-beta</property>
      </product>
    </function>
    <function name="aerosim/basis/vw" copyto="aerosim/plain/basis/vw">
      <product>
        <property>aerosim/plain/basis/sasb</property>
        <property>aerosim/plain/basis/cos-beta</property>
      </product>
    </function>
    <function name="aerosim/basis/up" copyto="aerosim/plain/basis/up">
      <product>
        <property>aerosim/plain/basis/cacb</property>
        <property>aerosim/plain/state/p-hat</property>
      </product>
    </function>
    <function name="aerosim/basis/ur" copyto="aerosim/plain/basis/ur">
      <product>
        <property>aerosim/plain/basis/cacb</property>
        <property>aerosim/plain/state/r-hat</property>
      </product>
    </function>
    <function name="aerosim/basis/wp" copyto="aerosim/plain/basis/wp">
      <product>
        <property>aerosim/plain/basis/sacb</property>
        <property>aerosim/plain/state/p-hat</property>
      </product>
    </function>
    <function name="aerosim/basis/wr" copyto="aerosim/plain/basis/wr">
      <product>
        <property>aerosim/plain/basis/sacb</property>
        <property>aerosim/plain/state/r-hat</property>
      </product>
    </function>
    <function name="aerosim/basis/A2" copyto="aerosim/plain/basis/A2">
      <product>
        <property>aerosim/plain/basis/cacb</property>
        <property>aerosim/plain/state/alphadot-hat</property>
      </product>
    </function>
    <function name="aerosim/basis/de_alpha" copyto="aerosim/plain/basis/de_alpha">
      <product>
        <property>aerosim/plain/controls/de-rad</property>
        <property>aero/alpha-rad</property>
      </product>
    </function>
    <function name="aerosim/basis/de3" copyto="aerosim/plain/basis/de3">
      <product>
        <property>aerosim/plain/controls/de-rad</property>
        <property>aerosim/plain/controls/de-rad</property>
        <property>aerosim/plain/controls/de-rad</property>
      </product>
    </function>
    <function name="aerosim/basis/da2" copyto="aerosim/plain/basis/da2">
      <product>
        <property>aerosim/plain/controls/da-rad</property>
        <property>aerosim/plain/controls/da-rad</property>
      </product>
    </function>
    <function name="aerosim/basis/dr_alpha" copyto="aerosim/plain/basis/dr_alpha">
      <product>
        <property>aerosim/plain/controls/dr-rad</property>
        <property>aero/alpha-rad</property>
      </product>
    </function>
    <function name="aerosim/basis/dr_absdr" copyto="aerosim/plain/basis/dr_absdr">
      <product>
        <property>aerosim/plain/controls/dr-rad</property>
        <abs>
          <property>aerosim/plain/controls/dr-rad</property>
        </abs>
      </product>
    </function>
    <function name="aerosim/mach/lnmach0" copyto="aerosim/plain/mach/lnmach0">
      <description>lnmach of {}</description>
      <ln>
        <max>
          <property>velocities/mach</property>
          <value>1e-12</value>
        </max>
      </ln>
    </function>
    <function name="aerosim/mach/omx0" copyto="aerosim/plain/mach/omx0">
      <description>omx of {'xi': 11.999999772371797}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>11.999999772371797</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/m2_0" copyto="aerosim/plain/mach/m2_0">
      <description>m2_ of {}</description>
      <product>
        <property>velocities/mach</property>
        <property>velocities/mach</property>
      </product>
    </function>
    <function name="aerosim/mach/m3_0" copyto="aerosim/plain/mach/m3_0">
      <description>m3_ of {}</description>
      <product>
        <property>aerosim/plain/mach/m2_0</property>
        <property>velocities/mach</property>
      </product>
    </function>
    <function name="aerosim/mach/omx1" copyto="aerosim/plain/mach/omx1">
      <description>omx of {'xi': 4.052519125054479}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>4.052519125054479</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx2" copyto="aerosim/plain/mach/omx2">
      <description>omx of {'xi': 9.464848726880266}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>9.464848726880266</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx3" copyto="aerosim/plain/mach/omx3">
      <description>omx of {'xi': 10.741646995870424}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>10.741646995870424</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx4" copyto="aerosim/plain/mach/omx4">
      <description>omx of {'xi': 1.3448435606733125}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>1.3448435606733125</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx5" copyto="aerosim/plain/mach/omx5">
      <description>omx of {'xi': 0.859367416085929}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>0.859367416085929</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx6" copyto="aerosim/plain/mach/omx6">
      <description>omx of {'xi': 9.091628031752215}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>9.091628031752215</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx7" copyto="aerosim/plain/mach/omx7">
      <description>omx of {'xi': 0.5000579540031997}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>0.5000579540031997</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx8" copyto="aerosim/plain/mach/omx8">
      <description>omx of {'xi': 1.418639457420519}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>1.418639457420519</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx9" copyto="aerosim/plain/mach/omx9">
      <description>omx of {'xi': 6.3135824114828525}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>6.3135824114828525</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/pow22" copyto="aerosim/plain/mach/pow22">
      <description>pow of {'y': 5.999999999999999}</description>
      <exp>
        <product>
          <value>5.999999999999999</value>
          <property>aerosim/plain/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/omx10" copyto="aerosim/plain/mach/omx10">
      <description>omx of {'xi': 0.5000000000000001}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>0.5000000000000001</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx11" copyto="aerosim/plain/mach/omx11">
      <description>omx of {'xi': 0.7912080992997088}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>0.7912080992997088</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx12" copyto="aerosim/plain/mach/omx12">
      <description>omx of {'xi': 5.693613493468727}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>5.693613493468727</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx13" copyto="aerosim/plain/mach/omx13">
      <description>omx of {'xi': 6.441579660260648}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>6.441579660260648</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx14" copyto="aerosim/plain/mach/omx14">
      <description>omx of {'xi': 6.3347914951414905}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>6.3347914951414905</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx15" copyto="aerosim/plain/mach/omx15">
      <description>omx of {'xi': 5.532015505579735}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>5.532015505579735</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx16" copyto="aerosim/plain/mach/omx16">
      <description>omx of {'xi': 6.667862090926545}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>6.667862090926545</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx17" copyto="aerosim/plain/mach/omx17">
      <description>omx of {'xi': 11.999999999947024}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>11.999999999947024</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx18" copyto="aerosim/plain/mach/omx18">
      <description>omx of {'xi': 0.500022666241222}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>0.500022666241222</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/hsub0" copyto="aerosim/plain/mach/hsub0">
      <description>hsub of {'h': 8.0}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <exp>
            <min>
              <product>
                <value>16.0</value>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
              </product>
              <value>700.0</value>
            </min>
          </exp>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsup0" copyto="aerosim/plain/mach/hsup0">
      <description>hsup of {'h': 8.0}</description>
      <difference>
        <value>1.0</value>
        <property>aerosim/plain/mach/hsub0</property>
      </difference>
    </function>
    <function name="aerosim/mach/omx19" copyto="aerosim/plain/mach/omx19">
      <description>omx of {'xi': 5.819263431704208}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>5.819263431704208</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx20" copyto="aerosim/plain/mach/omx20">
      <description>omx of {'xi': 5.997024170047017}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>5.997024170047017</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx21" copyto="aerosim/plain/mach/omx21">
      <description>omx of {'xi': 11.999885238086101}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>11.999885238086101</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx22" copyto="aerosim/plain/mach/omx22">
      <description>omx of {'xi': 0.5023280165418191}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>0.5023280165418191</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx23" copyto="aerosim/plain/mach/omx23">
      <description>omx of {'xi': 6.324420833161967}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>6.324420833161967</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/hsub1" copyto="aerosim/plain/mach/hsub1">
      <description>hsub of {'h': 10.0}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <exp>
            <min>
              <product>
                <value>20.0</value>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
              </product>
              <value>700.0</value>
            </min>
          </exp>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsup1" copyto="aerosim/plain/mach/hsup1">
      <description>hsup of {'h': 10.0}</description>
      <difference>
        <value>1.0</value>
        <property>aerosim/plain/mach/hsub1</property>
      </difference>
    </function>
    <function name="aerosim/mach/omx24" copyto="aerosim/plain/mach/omx24">
      <description>omx of {'xi': 5.849576928810436}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>5.849576928810436</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx25" copyto="aerosim/plain/mach/omx25">
      <description>omx of {'xi': 5.829575799722297}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>5.829575799722297</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx26" copyto="aerosim/plain/mach/omx26">
      <description>omx of {'xi': 11.999999999999998}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>11.999999999999998</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx27" copyto="aerosim/plain/mach/omx27">
      <description>omx of {'xi': 1.6970910964144656}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>1.6970910964144656</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx28" copyto="aerosim/plain/mach/omx28">
      <description>omx of {'xi': 0.5045315158716156}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>0.5045315158716156</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx29" copyto="aerosim/plain/mach/omx29">
      <description>omx of {'xi': 2.7513945739120684}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>2.7513945739120684</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx30" copyto="aerosim/plain/mach/omx30">
      <description>omx of {'xi': 11.99999999922407}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>11.99999999922407</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx31" copyto="aerosim/plain/mach/omx31">
      <description>omx of {'xi': 0.5008731799630638}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>0.5008731799630638</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx32" copyto="aerosim/plain/mach/omx32">
      <description>omx of {'xi': 5.813828885836524}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>5.813828885836524</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx33" copyto="aerosim/plain/mach/omx33">
      <description>omx of {'xi': 7.567149314051423}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>7.567149314051423</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx34" copyto="aerosim/plain/mach/omx34">
      <description>omx of {'xi': 0.5000873647540204}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>0.5000873647540204</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx35" copyto="aerosim/plain/mach/omx35">
      <description>omx of {'xi': 0.5000007712191329}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>0.5000007712191329</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx36" copyto="aerosim/plain/mach/omx36">
      <description>omx of {'xi': 6.224816590754622}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>6.224816590754622</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx37" copyto="aerosim/plain/mach/omx37">
      <description>omx of {'xi': 0.5000019196783372}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>0.5000019196783372</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx38" copyto="aerosim/plain/mach/omx38">
      <description>omx of {'xi': 0.5000291982524931}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>0.5000291982524931</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx39" copyto="aerosim/plain/mach/omx39">
      <description>omx of {'xi': 5.831451198832161}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>5.831451198832161</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx40" copyto="aerosim/plain/mach/omx40">
      <description>omx of {'xi': 3.4819623068073047}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <product>
            <value>3.4819623068073047</value>
            <property>aerosim/plain/mach/lnmach0</property>
          </product>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/hsub2" copyto="aerosim/plain/mach/hsub2">
      <description>hsub of {'h': 36.181866426289986}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <exp>
            <min>
              <product>
                <value>72.36373285257997</value>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
              </product>
              <value>700.0</value>
            </min>
          </exp>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsub3" copyto="aerosim/plain/mach/hsub3">
      <description>hsub of {'h': 5.396583977613291}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <exp>
            <min>
              <product>
                <value>10.793167955226583</value>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
              </product>
              <value>700.0</value>
            </min>
          </exp>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsub4" copyto="aerosim/plain/mach/hsub4">
      <description>hsub of {'h': 12.482514149725574}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <exp>
            <min>
              <product>
                <value>24.96502829945115</value>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
              </product>
              <value>700.0</value>
            </min>
          </exp>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsub5" copyto="aerosim/plain/mach/hsub5">
      <description>hsub of {'h': 14.265264565813414}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <exp>
            <min>
              <product>
                <value>28.530529131626828</value>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
              </product>
              <value>700.0</value>
            </min>
          </exp>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsub6" copyto="aerosim/plain/mach/hsub6">
      <description>hsub of {'h': 16.92882000507347}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <exp>
            <min>
              <product>
                <value>33.85764001014694</value>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
              </product>
              <value>700.0</value>
            </min>
          </exp>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsub7" copyto="aerosim/plain/mach/hsub7">
      <description>hsub of {'h': 10.782030566609338}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <exp>
            <min>
              <product>
                <value>21.564061133218676</value>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
              </product>
              <value>700.0</value>
            </min>
          </exp>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsub8" copyto="aerosim/plain/mach/hsub8">
      <description>hsub of {'h': 14.437341965262847}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <exp>
            <min>
              <product>
                <value>28.874683930525695</value>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
              </product>
              <value>700.0</value>
            </min>
          </exp>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsub9" copyto="aerosim/plain/mach/hsub9">
      <description>hsub of {'h': 6.844368631100646}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <exp>
            <min>
              <product>
                <value>13.688737262201292</value>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
              </product>
              <value>700.0</value>
            </min>
          </exp>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsub10" copyto="aerosim/plain/mach/hsub10">
      <description>hsub of {'h': 5.125810386905437}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <exp>
            <min>
              <product>
                <value>10.251620773810874</value>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
              </product>
              <value>700.0</value>
            </min>
          </exp>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/coeff/CD">
      <description>CD, Eq. 31</description>
      <sum>
        <product>
          <property>aerosim/plain/mach/hsub2</property>
          <value>0.060233293586876</value>
          <sqrt>
            <quotient>
              <sum>
                <value>1.4437695591964517</value>
                <product>
                  <value>7.69094191399703e-05</value>
                  <property>aerosim/plain/mach/m2_0</property>
                </product>
                <product>
                  <value>0.00012889178120588092</value>
                  <property>aerosim/plain/mach/m3_0</property>
                </product>
              </sum>
              <sum>
                <value>0.44376955919645167</value>
                <product>
                  <property>aerosim/plain/mach/omx0</property>
                  <property>aerosim/plain/mach/omx0</property>
                </product>
              </sum>
            </quotient>
          </sqrt>
          <property>aerosim/plain/basis/uu</property>
        </product>
        <product>
          <difference>
            <value>1.0</value>
            <property>aerosim/plain/mach/hsub2</property>
          </difference>
          <quotient>
            <sum>
              <value>-4.5478733058751315</value>
              <product>
                <value>5.368013881392667</value>
                <exp>
                  <product>
                    <value>0.0017213128029354885</value>
                    <property>aerosim/plain/mach/lnmach0</property>
                  </product>
                </exp>
              </product>
            </sum>
            <sum>
              <value>1.0</value>
              <product>
                <value>4.999983277531353</value>
                <exp>
                  <product>
                    <value>1.831298841199545</value>
                    <property>aerosim/plain/mach/lnmach0</property>
                  </product>
                </exp>
              </product>
            </sum>
          </quotient>
          <property>aerosim/plain/basis/uu</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub3</property>
          <value>0.014051696913319185</value>
          <sqrt>
            <quotient>
              <sum>
                <value>1.013585577593046</value>
                <product>
                  <value>2.587429972602241e-05</value>
                  <property>aerosim/plain/mach/m2_0</property>
                </product>
                <product>
                  <value>0.002586756906604419</value>
                  <property>aerosim/plain/mach/m3_0</property>
                </product>
              </sum>
              <sum>
                <value>0.013585577593046022</value>
                <product>
                  <property>aerosim/plain/mach/omx1</property>
                  <property>aerosim/plain/mach/omx1</property>
                </product>
              </sum>
            </quotient>
          </sqrt>
          <property>aerosim/plain/basis/uw</property>
        </product>
        <product>
          <difference>
            <value>1.0</value>
            <property>aerosim/plain/mach/hsub3</property>
          </difference>
          <quotient>
            <sum>
              <value>0.37468474150448583</value>
              <product>
                <value>-0.6776574655751143</value>
                <exp>
                  <product>
                    <value>0.792354348528272</value>
                    <property>aerosim/plain/mach/lnmach0</property>
                  </product>
                </exp>
              </product>
            </sum>
            <sum>
              <value>1.0</value>
              <product>
                <value>2.5753365087202225</value>
                <exp>
                  <product>
                    <value>5.978680638788574</value>
                    <property>aerosim/plain/mach/lnmach0</property>
                  </product>
                </exp>
              </product>
            </sum>
          </quotient>
          <property>aerosim/plain/basis/uw</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub4</property>
          <value>4.242861980846775</value>
          <sqrt>
            <quotient>
              <sum>
                <value>4.5243374333381166</value>
                <product>
                  <value>2.4167505710128725</value>
                  <property>aerosim/plain/mach/m2_0</property>
                </product>
                <product>
                  <value>2.722667189042433</value>
                  <property>aerosim/plain/mach/m3_0</property>
                </product>
              </sum>
              <sum>
                <value>3.5243374333381166</value>
                <product>
                  <property>aerosim/plain/mach/omx2</property>
                  <property>aerosim/plain/mach/omx2</property>
                </product>
              </sum>
            </quotient>
          </sqrt>
          <property>aerosim/plain/basis/ww</property>
        </product>
        <product>
          <difference>
            <value>1.0</value>
            <property>aerosim/plain/mach/hsub4</property>
          </difference>
          <quotient>
            <sum>
              <value>11.893444223955148</value>
              <product>
                <value>12.217189257981198</value>
                <exp>
                  <product>
                    <value>0.0004306546318739908</value>
                    <property>aerosim/plain/mach/lnmach0</property>
                  </product>
                </exp>
              </product>
            </sum>
            <sum>
              <value>1.0</value>
              <product>
                <value>4.160903037722971</value>
                <exp>
                  <product>
                    <value>0.8871282508489636</value>
                    <property>aerosim/plain/mach/lnmach0</property>
                  </product>
                </exp>
              </product>
            </sum>
          </quotient>
          <property>aerosim/plain/basis/ww</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub0</property>
          <sum>
            <product>
              <quotient>
                <value>1.6615991791517213</value>
                <sqrt>
                  <sum>
                    <value>5.792258555458552</value>
                    <product>
                      <property>aerosim/plain/mach/omx3</property>
                      <property>aerosim/plain/mach/omx3</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/vv</property>
            </product>
            <product>
              <quotient>
                <value>43.28097180108985</value>
                <sqrt>
                  <sum>
                    <value>539004845.3687803</value>
                    <product>
                      <property>aerosim/plain/mach/omx4</property>
                      <property>aerosim/plain/mach/omx4</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/de-rad</property>
            </product>
            <product>
              <quotient>
                <value>2.817709999549912e-06</value>
                <sqrt>
                  <sum>
                    <value>268176778842.46844</value>
                    <product>
                      <property>aerosim/plain/mach/omx5</property>
                      <property>aerosim/plain/mach/omx5</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/de_alpha</property>
            </product>
            <product>
              <quotient>
                <value>73439.82944719998</value>
                <sqrt>
                  <sum>
                    <value>26400977276.411278</value>
                    <product>
                      <property>aerosim/plain/mach/omx6</property>
                      <property>aerosim/plain/mach/omx6</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/de-rad</property>
              <property>aerosim/plain/controls/de-rad</property>
            </product>
            <product>
              <quotient>
                <value>9440145.98430793</value>
                <sqrt>
                  <sum>
                    <value>1222446588331098.2</value>
                    <product>
                      <property>aerosim/plain/mach/omx7</property>
                      <property>aerosim/plain/mach/omx7</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/da2</property>
            </product>
            <product>
              <quotient>
                <value>32.98997955631099</value>
                <sqrt>
                  <sum>
                    <value>30147.643071702125</value>
                    <product>
                      <property>aerosim/plain/mach/omx8</property>
                      <property>aerosim/plain/mach/omx8</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/dr-rad</property>
              <property>aerosim/plain/controls/dr-rad</property>
            </product>
          </sum>
        </product>
        <product>
          <property>aerosim/plain/mach/hsup0</property>
          <sum>
            <product>
              <quotient>
                <value>1.1875324781729553</value>
                <sum>
                  <value>0.59287435477253</value>
                  <exp>
                    <product>
                      <value>0.823729814653164</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/vv</property>
            </product>
            <product>
              <quotient>
                <value>215281.0809185533</value>
                <sum>
                  <value>115479578.44344307</value>
                  <exp>
                    <product>
                      <value>0.8548278632207323</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/controls/de-rad</property>
            </product>
            <product>
              <quotient>
                <value>-3.425225006518488e-11</value>
                <sum>
                  <value>3.171479749883452</value>
                  <exp>
                    <product>
                      <value>1.74634994589067</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/de_alpha</property>
            </product>
            <product>
              <quotient>
                <value>689705284.6034801</value>
                <sum>
                  <value>1525955592.5476465</value>
                  <exp>
                    <product>
                      <value>0.7841873022373856</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/controls/de-rad</property>
              <property>aerosim/plain/controls/de-rad</property>
            </product>
            <product>
              <quotient>
                <value>574772895.9381555</value>
                <sum>
                  <value>2128788501.666618</value>
                  <exp>
                    <product>
                      <value>4.437640127295713</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/da2</property>
            </product>
            <product>
              <quotient>
                <value>119112.68309847235</value>
                <sum>
                  <value>626908.7535270873</value>
                  <exp>
                    <product>
                      <value>0.0012970983217951734</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/controls/dr-rad</property>
              <property>aerosim/plain/controls/dr-rad</property>
            </product>
          </sum>
        </product>
      </sum>
    </function>
    <function name="aerosim/coeff/CS">
      <description>CS, Eq. 31</description>
      <sum>
        <product>
          <value>0.050028887903465505</value>
          <property>aerosim/plain/basis/up</property>
        </product>
        <product>
          <value>-0.46999999998932496</value>
          <property>aerosim/plain/basis/ur</property>
        </product>
        <product>
          <value>0.09525824796630483</value>
          <property>aerosim/plain/basis/wp</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub0</property>
          <sum>
            <product>
              <quotient>
                <value>1.451859788029241</value>
                <sqrt>
                  <sum>
                    <value>1.869362010415747</value>
                    <product>
                      <property>aerosim/plain/mach/omx9</property>
                      <property>aerosim/plain/mach/omx9</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/uv</property>
            </product>
            <product>
              <quotient>
                <value>0.26596091231742425</value>
                <sqrt>
                  <sum>
                    <value>0.8363422653175623</value>
                    <product>
                      <property>aerosim/plain/mach/omx10</property>
                      <property>aerosim/plain/mach/omx10</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/vw</property>
            </product>
            <product>
              <quotient>
                <value>8145.221546166993</value>
                <sqrt>
                  <sum>
                    <value>204767388947.85806</value>
                    <product>
                      <property>aerosim/plain/mach/omx11</property>
                      <property>aerosim/plain/mach/omx11</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/da-rad</property>
            </product>
            <product>
              <quotient>
                <value>-0.45929599897796386</value>
                <sqrt>
                  <sum>
                    <value>1.9596686762612212</value>
                    <product>
                      <property>aerosim/plain/mach/omx12</property>
                      <property>aerosim/plain/mach/omx12</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/dr-rad</property>
            </product>
          </sum>
        </product>
        <product>
          <property>aerosim/plain/mach/hsup0</property>
          <sum>
            <product>
              <quotient>
                <value>21.177770892376625</value>
                <sum>
                  <value>50.66001329746098</value>
                  <property>aerosim/plain/mach/pow22</property>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/uv</property>
            </product>
            <product>
              <quotient>
                <value>4.750050103433089e+31</value>
                <sum>
                  <value>1.710564491525047e+32</value>
                  <exp>
                    <product>
                      <value>5.997754007930912</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/vw</property>
            </product>
            <product>
              <quotient>
                <value>329327741.8123831</value>
                <sum>
                  <value>18295985652.89289</value>
                  <exp>
                    <product>
                      <value>0.17152511228136524</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/controls/da-rad</property>
            </product>
            <product>
              <quotient>
                <value>-4.696890909747509</value>
                <sum>
                  <value>23.491521636883217</value>
                  <property>aerosim/plain/mach/pow22</property>
                </sum>
              </quotient>
              <property>aerosim/plain/controls/dr-rad</property>
            </product>
          </sum>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub1</property>
          <sum>
            <product>
              <quotient>
                <value>-0.0016201341309774239</value>
                <sqrt>
                  <sum>
                    <value>0.0013246814053316045</value>
                    <product>
                      <property>aerosim/plain/mach/omx13</property>
                      <property>aerosim/plain/mach/omx13</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/dr_alpha</property>
            </product>
            <product>
              <quotient>
                <value>0.05262200373608537</value>
                <sqrt>
                  <sum>
                    <value>13.25518978038659</value>
                    <product>
                      <property>aerosim/plain/mach/omx14</property>
                      <property>aerosim/plain/mach/omx14</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/dr_absdr</property>
            </product>
          </sum>
        </product>
        <product>
          <property>aerosim/plain/mach/hsup1</property>
          <sum>
            <product>
              <quotient>
                <value>0.01150954770070831</value>
                <sum>
                  <value>0.2801034261120869</value>
                  <exp>
                    <product>
                      <value>5.718743256866407</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/dr_alpha</property>
            </product>
            <product>
              <quotient>
                <value>0.03603806513984007</value>
                <sum>
                  <value>0.27151611566530015</value>
                  <exp>
                    <product>
                      <value>5.942730953901236</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/dr_absdr</property>
            </product>
          </sum>
        </product>
      </sum>
    </function>
    <function name="aerosim/coeff/CL">
      <description>CL, Eq. 31</description>
      <sum>
        <product>
          <sum>
            <value>0.24193271411889633</value>
            <product>
              <value>-0.01623057625450508</value>
              <property>aerosim/plain/mach/hsup0</property>
            </product>
          </sum>
          <property>aerosim/plain/basis/wq</property>
        </product>
        <product>
          <sum>
            <value>1.0</value>
            <product>
              <value>-0.4</value>
              <property>aerosim/plain/mach/hsup0</property>
            </product>
          </sum>
          <property>aerosim/plain/basis/A2</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub5</property>
          <value>0.039995482298831944</value>
          <sqrt>
            <quotient>
              <sum>
                <value>24.467821484930113</value>
                <product>
                  <value>0.0014578714413836032</value>
                  <property>aerosim/plain/mach/m2_0</property>
                </product>
                <product>
                  <value>0.04883343755033284</value>
                  <property>aerosim/plain/mach/m3_0</property>
                </product>
              </sum>
              <sum>
                <value>23.467821484930113</value>
                <product>
                  <property>aerosim/plain/mach/omx15</property>
                  <property>aerosim/plain/mach/omx15</property>
                </product>
              </sum>
            </quotient>
          </sqrt>
          <property>aerosim/plain/basis/uu</property>
        </product>
        <product>
          <difference>
            <value>1.0</value>
            <property>aerosim/plain/mach/hsub5</property>
          </difference>
          <quotient>
            <sum>
              <value>-1.0194554232608142</value>
              <product>
                <value>0.4702001983203997</value>
                <exp>
                  <product>
                    <value>0.15937777072158493</value>
                    <property>aerosim/plain/mach/lnmach0</property>
                  </product>
                </exp>
              </product>
            </sum>
            <sum>
              <value>1.0</value>
              <product>
                <value>2.1275200883078775</value>
                <exp>
                  <product>
                    <value>1.2201420891321626</value>
                    <property>aerosim/plain/mach/lnmach0</property>
                  </product>
                </exp>
              </product>
            </sum>
          </quotient>
          <property>aerosim/plain/basis/uu</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub6</property>
          <value>4.569485238438813</value>
          <sqrt>
            <quotient>
              <sum>
                <value>5.197475381969</value>
                <product>
                  <value>2.3375770528684394</value>
                  <property>aerosim/plain/mach/m2_0</property>
                </product>
                <product>
                  <value>2.9999841544134767</value>
                  <property>aerosim/plain/mach/m3_0</property>
                </product>
              </sum>
              <sum>
                <value>4.197475381969</value>
                <product>
                  <property>aerosim/plain/mach/omx16</property>
                  <property>aerosim/plain/mach/omx16</property>
                </product>
              </sum>
            </quotient>
          </sqrt>
          <property>aerosim/plain/basis/uw</property>
        </product>
        <product>
          <difference>
            <value>1.0</value>
            <property>aerosim/plain/mach/hsub6</property>
          </difference>
          <quotient>
            <sum>
              <value>12.82774030239449</value>
              <product>
                <value>8.539150023323522</value>
                <exp>
                  <product>
                    <value>3.557085460688586</value>
                    <property>aerosim/plain/mach/lnmach0</property>
                  </product>
                </exp>
              </product>
            </sum>
            <sum>
              <value>1.0</value>
              <product>
                <value>3.054414527078765</value>
                <exp>
                  <product>
                    <value>3.4893553932930343</value>
                    <property>aerosim/plain/mach/lnmach0</property>
                  </product>
                </exp>
              </product>
            </sum>
          </quotient>
          <property>aerosim/plain/basis/uw</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub7</property>
          <value>0.30787829492984237</value>
          <sqrt>
            <quotient>
              <sum>
                <value>1.0172385710584841</value>
                <product>
                  <value>2.312571840695249e-06</value>
                  <property>aerosim/plain/mach/m2_0</property>
                </product>
                <product>
                  <value>1.3007782682698258e-06</value>
                  <property>aerosim/plain/mach/m3_0</property>
                </product>
              </sum>
              <sum>
                <value>0.0172385710584842</value>
                <product>
                  <property>aerosim/plain/mach/omx17</property>
                  <property>aerosim/plain/mach/omx17</property>
                </product>
              </sum>
            </quotient>
          </sqrt>
          <property>aerosim/plain/basis/ww</property>
        </product>
        <product>
          <difference>
            <value>1.0</value>
            <property>aerosim/plain/mach/hsub7</property>
          </difference>
          <quotient>
            <sum>
              <value>-30.548793312565206</value>
              <product>
                <value>28.568532136262956</value>
                <exp>
                  <product>
                    <value>0.8430033848743566</value>
                    <property>aerosim/plain/mach/lnmach0</property>
                  </product>
                </exp>
              </product>
            </sum>
            <sum>
              <value>1.0</value>
              <product>
                <value>2.771610012277791</value>
                <exp>
                  <product>
                    <value>5.999999992215148</value>
                    <property>aerosim/plain/mach/lnmach0</property>
                  </product>
                </exp>
              </product>
            </sum>
          </quotient>
          <property>aerosim/plain/basis/ww</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub0</property>
          <sum>
            <product>
              <quotient>
                <value>-11832751246563.656</value>
                <sqrt>
                  <sum>
                    <value>1.3071888151538349e+29</value>
                    <product>
                      <property>aerosim/plain/mach/omx18</property>
                      <property>aerosim/plain/mach/omx18</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/vv</property>
            </product>
            <product>
              <value>2.4093912490828493</value>
              <property>aerosim/plain/basis/uq</property>
            </product>
            <product>
              <quotient>
                <value>2.7698300090662604</value>
                <sqrt>
                  <sum>
                    <value>1.9445084254748253</value>
                    <product>
                      <property>aerosim/plain/mach/omx19</property>
                      <property>aerosim/plain/mach/omx19</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/de-rad</property>
            </product>
            <product>
              <quotient>
                <value>-0.9399758443860814</value>
                <sqrt>
                  <sum>
                    <value>2.339436288594376</value>
                    <product>
                      <property>aerosim/plain/mach/omx20</property>
                      <property>aerosim/plain/mach/omx20</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/de_alpha</property>
            </product>
            <product>
              <quotient>
                <value>-2.0566881460073945</value>
                <sqrt>
                  <sum>
                    <value>23.05734521201812</value>
                    <product>
                      <property>aerosim/plain/mach/omx21</property>
                      <property>aerosim/plain/mach/omx21</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/de3</property>
            </product>
            <product>
              <quotient>
                <value>-1593195.7567403114</value>
                <sqrt>
                  <sum>
                    <value>78341750533644.3</value>
                    <product>
                      <property>aerosim/plain/mach/omx22</property>
                      <property>aerosim/plain/mach/omx22</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/da2</property>
            </product>
          </sum>
        </product>
        <product>
          <property>aerosim/plain/mach/hsup0</property>
          <sum>
            <product>
              <quotient>
                <value>-4.672739084702466</value>
                <sum>
                  <value>16.208184594107937</value>
                  <property>aerosim/plain/mach/pow22</property>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/vv</property>
            </product>
            <product>
              <quotient>
                <value>4.64015865098126</value>
                <sum>
                  <value>1.8181818181818181</value>
                  <property>aerosim/plain/mach/m2_0</property>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/uq</property>
            </product>
            <product>
              <quotient>
                <value>28.361010024046262</value>
                <sum>
                  <value>23.7248383635717</value>
                  <exp>
                    <product>
                      <value>5.999999999654714</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/controls/de-rad</property>
            </product>
            <product>
              <quotient>
                <value>-0.6414880123504269</value>
                <sum>
                  <value>0.66505983481004</value>
                  <exp>
                    <product>
                      <value>1.2623857312357158</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/de_alpha</property>
            </product>
            <product>
              <quotient>
                <value>-0.6747734393263023</value>
                <sum>
                  <value>0.3342166013605124</value>
                  <exp>
                    <product>
                      <value>5.3724777581073955</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/de3</property>
            </product>
            <product>
              <quotient>
                <value>-9.880488966224588e+21</value>
                <sum>
                  <value>5.48916053645645e+22</value>
                  <exp>
                    <product>
                      <value>0.0011686338460777602</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/da2</property>
            </product>
          </sum>
        </product>
      </sum>
    </function>
    <function name="aerosim/coeff/Cl">
      <description>Cl, Eq. 31</description>
      <sum>
        <product>
          <sum>
            <value>-0.029466481950133086</value>
            <product>
              <value>0.011292063227335954</value>
              <property>aerosim/plain/mach/hsup0</property>
            </product>
          </sum>
          <property>aerosim/plain/basis/up</property>
        </product>
        <product>
          <value>0.00950548870130697</value>
          <property>aerosim/plain/basis/ur</property>
        </product>
        <product>
          <sum>
            <value>-0.003400687734439477</value>
            <product>
              <value>0.0019562813817553416</value>
              <property>aerosim/plain/mach/hsup1</property>
            </product>
          </sum>
          <property>aerosim/plain/basis/wp</property>
        </product>
        <product>
          <value>0.019999067118776685</value>
          <property>aerosim/plain/basis/wr</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub0</property>
          <sum>
            <product>
              <quotient>
                <value>-0.07124501627361117</value>
                <sqrt>
                  <sum>
                    <value>1.8724801058955174</value>
                    <product>
                      <property>aerosim/plain/mach/omx23</property>
                      <property>aerosim/plain/mach/omx23</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/uv</property>
            </product>
            <product>
              <quotient>
                <value>-0.07158042697875816</value>
                <sqrt>
                  <sum>
                    <value>2.5900067068875594</value>
                    <product>
                      <property>aerosim/plain/mach/omx10</property>
                      <property>aerosim/plain/mach/omx10</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/vw</property>
            </product>
            <product>
              <quotient>
                <value>-0.09048986395712139</value>
                <sqrt>
                  <sum>
                    <value>1.8886137969053918</value>
                    <product>
                      <property>aerosim/plain/mach/omx24</property>
                      <property>aerosim/plain/mach/omx24</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/da-rad</property>
            </product>
            <product>
              <quotient>
                <value>0.07590947883250661</value>
                <sqrt>
                  <sum>
                    <value>2.1875945373780463</value>
                    <product>
                      <property>aerosim/plain/mach/omx25</property>
                      <property>aerosim/plain/mach/omx25</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/da-rad</property>
              <property>aero/alpha-rad</property>
            </product>
            <product>
              <quotient>
                <value>0.08980516823987218</value>
                <sqrt>
                  <sum>
                    <value>21.44652163589346</value>
                    <product>
                      <property>aerosim/plain/mach/omx26</property>
                      <property>aerosim/plain/mach/omx26</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/da-rad</property>
              <abs>
                <property>aerosim/plain/controls/da-rad</property>
              </abs>
            </product>
            <product>
              <quotient>
                <value>0.33932737010883013</value>
                <sqrt>
                  <sum>
                    <value>14685.8252861886</value>
                    <product>
                      <property>aerosim/plain/mach/omx27</property>
                      <property>aerosim/plain/mach/omx27</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/dr-rad</property>
            </product>
          </sum>
        </product>
        <product>
          <property>aerosim/plain/mach/hsup0</property>
          <sum>
            <product>
              <quotient>
                <value>-1.038819142016332</value>
                <sum>
                  <value>50.64188432781616</value>
                  <property>aerosim/plain/mach/pow22</property>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/uv</property>
            </product>
            <product>
              <quotient>
                <value>-1.3998768817938153e+32</value>
                <sum>
                  <value>3.1972189874651346e+33</value>
                  <exp>
                    <product>
                      <value>5.923094289356147</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/vw</property>
            </product>
            <product>
              <quotient>
                <value>-0.8355158407286861</value>
                <sum>
                  <value>20.892815765907525</value>
                  <property>aerosim/plain/mach/pow22</property>
                </sum>
              </quotient>
              <property>aerosim/plain/controls/da-rad</property>
            </product>
            <product>
              <quotient>
                <value>0.04706537018458818</value>
                <sum>
                  <value>0.5134082648677495</value>
                  <exp>
                    <product>
                      <value>0.9222448914439249</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/controls/da-rad</property>
              <property>aero/alpha-rad</property>
            </product>
            <product>
              <quotient>
                <value>0.03185593312468102</value>
                <sum>
                  <value>0.2869353507142173</value>
                  <exp>
                    <product>
                      <value>2.2758332106089587</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/controls/da-rad</property>
              <abs>
                <property>aerosim/plain/controls/da-rad</property>
              </abs>
            </product>
            <product>
              <quotient>
                <value>4.808626276365496</value>
                <sum>
                  <value>1716.3849435274594</value>
                  <exp>
                    <product>
                      <value>0.0021320749147730506</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/controls/dr-rad</property>
            </product>
          </sum>
        </product>
      </sum>
    </function>
    <function name="aerosim/coeff/Cm">
      <description>Cm, Eq. 31</description>
      <sum>
        <product>
          <sum>
            <value>-0.393140656391917</value>
            <product>
              <value>0.026374674700452516</value>
              <property>aerosim/plain/mach/hsup0</property>
            </product>
          </sum>
          <property>aerosim/plain/basis/wq</property>
        </product>
        <product>
          <sum>
            <value>-1.0</value>
            <product>
              <value>0.19999999999999996</value>
              <property>aerosim/plain/mach/hsup0</property>
            </product>
          </sum>
          <property>aerosim/plain/basis/A2</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub8</property>
          <value>-0.019973766783818146</value>
          <sqrt>
            <quotient>
              <sum>
                <value>15067.602161370802</value>
                <product>
                  <value>0.09222894163737425</value>
                  <property>aerosim/plain/mach/m2_0</property>
                </product>
                <product>
                  <value>0.11347496795150487</value>
                  <property>aerosim/plain/mach/m3_0</property>
                </product>
              </sum>
              <sum>
                <value>15066.602161370802</value>
                <product>
                  <property>aerosim/plain/mach/omx28</property>
                  <property>aerosim/plain/mach/omx28</property>
                </product>
              </sum>
            </quotient>
          </sqrt>
          <property>aerosim/plain/basis/uu</property>
        </product>
        <product>
          <difference>
            <value>1.0</value>
            <property>aerosim/plain/mach/hsub8</property>
          </difference>
          <quotient>
            <sum>
              <value>-0.05787737438352797</value>
              <product>
                <value>-0.06504907700603756</value>
                <exp>
                  <product>
                    <value>0.46333300488457</value>
                    <property>aerosim/plain/mach/lnmach0</property>
                  </product>
                </exp>
              </product>
            </sum>
            <sum>
              <value>1.0</value>
              <product>
                <value>1.2658221243140593</value>
                <exp>
                  <product>
                    <value>0.00014329175558536758</value>
                    <property>aerosim/plain/mach/lnmach0</property>
                  </product>
                </exp>
              </product>
            </sum>
          </quotient>
          <property>aerosim/plain/basis/uu</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub9</property>
          <value>0.05034197427597861</value>
          <sqrt>
            <quotient>
              <sum>
                <value>2.0066911527434685</value>
                <product>
                  <value>0.0030994592761050504</value>
                  <property>aerosim/plain/mach/m2_0</property>
                </product>
                <product>
                  <value>0.14750837644072137</value>
                  <property>aerosim/plain/mach/m3_0</property>
                </product>
              </sum>
              <sum>
                <value>1.0066911527434683</value>
                <product>
                  <property>aerosim/plain/mach/omx29</property>
                  <property>aerosim/plain/mach/omx29</property>
                </product>
              </sum>
            </quotient>
          </sqrt>
          <property>aerosim/plain/basis/uw</property>
        </product>
        <product>
          <difference>
            <value>1.0</value>
            <property>aerosim/plain/mach/hsub9</property>
          </difference>
          <quotient>
            <sum>
              <value>-0.19585340399247902</value>
              <product>
                <value>-0.13143888982577337</value>
                <exp>
                  <product>
                    <value>0.0004411127993229144</value>
                    <property>aerosim/plain/mach/lnmach0</property>
                  </product>
                </exp>
              </product>
            </sum>
            <sum>
              <value>1.0</value>
              <product>
                <value>0.37336201842039707</value>
                <exp>
                  <product>
                    <value>2.0352290287710986</value>
                    <property>aerosim/plain/mach/lnmach0</property>
                  </product>
                </exp>
              </product>
            </sum>
          </quotient>
          <property>aerosim/plain/basis/uw</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub10</property>
          <value>-0.08428827004311654</value>
          <sqrt>
            <quotient>
              <sum>
                <value>1.2255327922284827</value>
                <product>
                  <value>8.400824645371301e-08</value>
                  <property>aerosim/plain/mach/m2_0</property>
                </product>
                <product>
                  <value>5.646214042531517e-09</value>
                  <property>aerosim/plain/mach/m3_0</property>
                </product>
              </sum>
              <sum>
                <value>0.2255327922284827</value>
                <product>
                  <property>aerosim/plain/mach/omx30</property>
                  <property>aerosim/plain/mach/omx30</property>
                </product>
              </sum>
            </quotient>
          </sqrt>
          <property>aerosim/plain/basis/ww</property>
        </product>
        <product>
          <difference>
            <value>1.0</value>
            <property>aerosim/plain/mach/hsub10</property>
          </difference>
          <quotient>
            <sum>
              <value>-0.023437549839637226</value>
              <product>
                <value>-0.11717150880184515</value>
                <exp>
                  <product>
                    <value>2.4337826868219485</value>
                    <property>aerosim/plain/mach/lnmach0</property>
                  </product>
                </exp>
              </product>
            </sum>
            <sum>
              <value>1.0</value>
              <product>
                <value>0.8944191084070076</value>
                <exp>
                  <product>
                    <value>0.023742192287553303</value>
                    <property>aerosim/plain/mach/lnmach0</property>
                  </product>
                </exp>
              </product>
            </sum>
          </quotient>
          <property>aerosim/plain/basis/ww</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub1</property>
          <quotient>
            <value>-177039.04347411348</value>
            <sqrt>
              <sum>
                <value>127227362530857.33</value>
                <product>
                  <property>aerosim/plain/mach/omx31</property>
                  <property>aerosim/plain/mach/omx31</property>
                </product>
              </sum>
            </sqrt>
          </quotient>
          <property>aerosim/plain/basis/vv</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsup1</property>
          <quotient>
            <value>-194762500.53305766</value>
            <sum>
              <value>2470754946.775315</value>
              <exp>
                <product>
                  <value>0.009633670932186698</value>
                  <property>aerosim/plain/mach/lnmach0</property>
                </product>
              </exp>
            </sum>
          </quotient>
          <property>aerosim/plain/basis/vv</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub0</property>
          <sum>
            <product>
              <value>-3.915260779820967</value>
              <property>aerosim/plain/basis/uq</property>
            </product>
            <product>
              <quotient>
                <value>-2.1984660595029313</value>
                <sqrt>
                  <sum>
                    <value>1.9321072697113857</value>
                    <product>
                      <property>aerosim/plain/mach/omx32</property>
                      <property>aerosim/plain/mach/omx32</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/de-rad</property>
            </product>
            <product>
              <quotient>
                <value>1.1095871446026004</value>
                <sqrt>
                  <sum>
                    <value>6.309539313245572</value>
                    <product>
                      <property>aerosim/plain/mach/omx33</property>
                      <property>aerosim/plain/mach/omx33</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/de_alpha</property>
            </product>
            <product>
              <quotient>
                <value>26535.303140281314</value>
                <sqrt>
                  <sum>
                    <value>6187851601.45711</value>
                    <product>
                      <property>aerosim/plain/mach/omx34</property>
                      <property>aerosim/plain/mach/omx34</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/de3</property>
            </product>
            <product>
              <quotient>
                <value>1.2257149195884722</value>
                <sqrt>
                  <sum>
                    <value>600.8918725298199</value>
                    <product>
                      <property>aerosim/plain/mach/omx35</property>
                      <property>aerosim/plain/mach/omx35</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/da2</property>
            </product>
          </sum>
        </product>
        <product>
          <property>aerosim/plain/mach/hsup0</property>
          <sum>
            <product>
              <quotient>
                <value>-7.540257809193749</value>
                <sum>
                  <value>1.8181818181818181</value>
                  <property>aerosim/plain/mach/m2_0</property>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/uq</property>
            </product>
            <product>
              <quotient>
                <value>-22.54084959851636</value>
                <sum>
                  <value>23.70492240012118</value>
                  <exp>
                    <product>
                      <value>5.999999999855036</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/controls/de-rad</property>
            </product>
            <product>
              <quotient>
                <value>1.1042789467008944</value>
                <sum>
                  <value>1.9143956855053539</value>
                  <exp>
                    <product>
                      <value>0.5087702788674051</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/de_alpha</property>
            </product>
            <product>
              <quotient>
                <value>0.5414364594149114</value>
                <sum>
                  <value>0.26880516326441983</value>
                  <exp>
                    <product>
                      <value>5.765220074535413</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/de3</property>
            </product>
            <product>
              <quotient>
                <value>159.92512428876944</value>
                <sum>
                  <value>3197.5506822842485</value>
                  <exp>
                    <product>
                      <value>0.06998660543228381</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/da2</property>
            </product>
          </sum>
        </product>
      </sum>
    </function>
    <function name="aerosim/coeff/Cn">
      <description>Cn, Eq. 31</description>
      <sum>
        <product>
          <value>-0.004802773238595669</value>
          <property>aerosim/plain/basis/up</property>
        </product>
        <product>
          <sum>
            <value>-0.03962733779367796</value>
            <product>
              <value>0.015185878131025177</value>
              <property>aerosim/plain/mach/hsup0</property>
            </product>
          </sum>
          <property>aerosim/plain/basis/ur</property>
        </product>
        <product>
          <value>-0.010004791811734517</value>
          <property>aerosim/plain/basis/wp</property>
        </product>
        <product>
          <sum>
            <value>-0.004573338677144973</value>
            <product>
              <value>0.0026308611681621855</value>
              <property>aerosim/plain/mach/hsup1</property>
            </product>
          </sum>
          <property>aerosim/plain/basis/wr</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub0</property>
          <sum>
            <product>
              <quotient>
                <value>0.07067656879915034</value>
                <sqrt>
                  <sum>
                    <value>1.8396474628116792</value>
                    <product>
                      <property>aerosim/plain/mach/omx36</property>
                      <property>aerosim/plain/mach/omx36</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/uv</property>
            </product>
            <product>
              <quotient>
                <value>-4009481987982476.0</value>
                <sqrt>
                  <sum>
                    <value>7.260823332025769e+33</value>
                    <product>
                      <property>aerosim/plain/mach/omx37</property>
                      <property>aerosim/plain/mach/omx37</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/vw</property>
            </product>
            <product>
              <quotient>
                <value>0.11597799869671847</value>
                <sqrt>
                  <sum>
                    <value>1715.5234044868514</value>
                    <product>
                      <property>aerosim/plain/mach/omx38</property>
                      <property>aerosim/plain/mach/omx38</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/da-rad</property>
            </product>
            <product>
              <quotient>
                <value>-0.06312019947863091</value>
                <sqrt>
                  <sum>
                    <value>1.9089955837376367</value>
                    <product>
                      <property>aerosim/plain/mach/omx39</property>
                      <property>aerosim/plain/mach/omx39</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/dr-rad</property>
            </product>
            <product>
              <quotient>
                <value>0.0540721094341025</value>
                <sqrt>
                  <sum>
                    <value>23.529988227735053</value>
                    <product>
                      <property>aerosim/plain/mach/omx26</property>
                      <property>aerosim/plain/mach/omx26</property>
                    </product>
                  </sum>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/dr_absdr</property>
            </product>
          </sum>
        </product>
        <product>
          <property>aerosim/plain/mach/hsup0</property>
          <sum>
            <product>
              <quotient>
                <value>0.9756486661751334</value>
                <sum>
                  <value>47.557642427704046</value>
                  <property>aerosim/plain/mach/pow22</property>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/uv</property>
            </product>
            <product>
              <quotient>
                <value>-0.06455646005020041</value>
                <sum>
                  <value>0.3504000828065763</value>
                  <exp>
                    <product>
                      <value>0.12752417910729708</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/vw</property>
            </product>
            <product>
              <quotient>
                <value>17.207120004856876</value>
                <sum>
                  <value>6144.465252481776</value>
                  <exp>
                    <product>
                      <value>0.25511001793694615</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/controls/da-rad</property>
            </product>
            <product>
              <quotient>
                <value>-0.5906755312724985</value>
                <sum>
                  <value>21.285408316509965</value>
                  <property>aerosim/plain/mach/pow22</property>
                </sum>
              </quotient>
              <property>aerosim/plain/controls/dr-rad</property>
            </product>
            <product>
              <quotient>
                <value>0.016891533025738373</value>
                <sum>
                  <value>0.28210095166066307</value>
                  <exp>
                    <product>
                      <value>1.982397754651307</value>
                      <property>aerosim/plain/mach/lnmach0</property>
                    </product>
                  </exp>
                </sum>
              </quotient>
              <property>aerosim/plain/basis/dr_absdr</property>
            </product>
          </sum>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub1</property>
          <quotient>
            <value>-4.0369210646311394e-05</value>
            <sqrt>
              <sum>
                <value>0.1798124104997189</value>
                <product>
                  <property>aerosim/plain/mach/omx40</property>
                  <property>aerosim/plain/mach/omx40</property>
                </product>
              </sum>
            </sqrt>
          </quotient>
          <property>aerosim/plain/basis/dr_alpha</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsup1</property>
          <quotient>
            <value>0.0068430244166195085</value>
            <sum>
              <value>148.81769789667783</value>
              <exp>
                <product>
                  <value>0.00324871226626014</value>
                  <property>aerosim/plain/mach/lnmach0</property>
                </product>
              </exp>
            </sum>
          </quotient>
          <property>aerosim/plain/basis/dr_alpha</property>
        </product>
      </sum>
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
