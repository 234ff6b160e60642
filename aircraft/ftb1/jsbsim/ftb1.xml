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
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.08333333491408478</value>
          </quotient>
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
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.24676009394195192</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx2" copyto="aerosim/plain/mach/omx2">
      <description>omx of {'xi': 9.464848726880266}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.10565409219483772</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx3" copyto="aerosim/plain/mach/omx3">
      <description>omx of {'xi': 10.741646995870424}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.09309559329071652</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx4" copyto="aerosim/plain/mach/omx4">
      <description>omx of {'xi': 1.3448435606733125}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.7435809110015277</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx5" copyto="aerosim/plain/mach/omx5">
      <description>omx of {'xi': 0.859367416085929}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>1.1636466327227015</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx6" copyto="aerosim/plain/mach/omx6">
      <description>omx of {'xi': 9.091628031752215}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.10999130150370566</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx7" copyto="aerosim/plain/mach/omx7">
      <description>omx of {'xi': 0.5000579540031997}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>1.999768210853419</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx8" copyto="aerosim/plain/mach/omx8">
      <description>omx of {'xi': 1.418639457420519}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.7049007376534402</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx9" copyto="aerosim/plain/mach/omx9">
      <description>omx of {'xi': 6.3135824114828525}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.15838868249842533</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/pow22" copyto="aerosim/plain/mach/pow22">
      <description>pow of {'y': 5.999999999999999}</description>
      <exp>
        <quotient>
          <property>aerosim/plain/mach/lnmach0</property>
          <value>0.16666666666666669</value>
        </quotient>
      </exp>
    </function>
    <function name="aerosim/mach/omx10" copyto="aerosim/plain/mach/omx10">
      <description>omx of {'xi': 0.5000000000000001}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>1.9999999999999996</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx11" copyto="aerosim/plain/mach/omx11">
      <description>omx of {'xi': 0.7912080992997088}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>1.2638899941558877</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx12" copyto="aerosim/plain/mach/omx12">
      <description>omx of {'xi': 5.693613493468727}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.1756353853571414</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx13" copyto="aerosim/plain/mach/omx13">
      <description>omx of {'xi': 6.441579660260648}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.15524142411359027</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx14" copyto="aerosim/plain/mach/omx14">
      <description>omx of {'xi': 6.3347914951414905}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.15785839214549627</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx15" copyto="aerosim/plain/mach/omx15">
      <description>omx of {'xi': 5.532015505579735}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.18076594308012586</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx16" copyto="aerosim/plain/mach/omx16">
      <description>omx of {'xi': 6.667862090926545}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.14997310777629524</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx17" copyto="aerosim/plain/mach/omx17">
      <description>omx of {'xi': 11.999999999947024}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.08333333333370123</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx18" copyto="aerosim/plain/mach/omx18">
      <description>omx of {'xi': 0.500022666241222}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>1.9999093391449934</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/hsub0" copyto="aerosim/plain/mach/hsub0">
      <description>hsub of {'h': 8.0}</description>
      <quotient>
        <value>1.0</value>
        <difference>
          <exp>
            <min>
              <quotient>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
                <value>0.0625</value>
              </quotient>
              <value>700.0</value>
            </min>
          </exp>
          <value>-1.0</value>
        </difference>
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
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.17184305397687483</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx20" copyto="aerosim/plain/mach/omx20">
      <description>omx of {'xi': 5.997024170047017}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.16674936962813006</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx21" copyto="aerosim/plain/mach/omx21">
      <description>omx of {'xi': 11.999885238086101}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.08333413029869051</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx22" copyto="aerosim/plain/mach/omx22">
      <description>omx of {'xi': 0.5023280165418191}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>1.9907310901834785</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx23" copyto="aerosim/plain/mach/omx23">
      <description>omx of {'xi': 6.324420833161967}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.15811724525928464</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/hsub1" copyto="aerosim/plain/mach/hsub1">
      <description>hsub of {'h': 10.0}</description>
      <quotient>
        <value>1.0</value>
        <difference>
          <exp>
            <min>
              <quotient>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
                <value>0.05</value>
              </quotient>
              <value>700.0</value>
            </min>
          </exp>
          <value>-1.0</value>
        </difference>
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
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.17095253420376147</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx25" copyto="aerosim/plain/mach/omx25">
      <description>omx of {'xi': 5.829575799722297}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.17153906808238722</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx26" copyto="aerosim/plain/mach/omx26">
      <description>omx of {'xi': 11.999999999999998}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.08333333333333334</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx27" copyto="aerosim/plain/mach/omx27">
      <description>omx of {'xi': 1.6970910964144656}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.589243560415085</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx28" copyto="aerosim/plain/mach/omx28">
      <description>omx of {'xi': 0.5045315158716156}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>1.9820367381261126</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx29" copyto="aerosim/plain/mach/omx29">
      <description>omx of {'xi': 2.7513945739120684}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.36345205063705227</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx30" copyto="aerosim/plain/mach/omx30">
      <description>omx of {'xi': 11.99999999922407}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.08333333333872174</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx31" copyto="aerosim/plain/mach/omx31">
      <description>omx of {'xi': 0.5008731799630638}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>1.9965133690602952</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx32" copyto="aerosim/plain/mach/omx32">
      <description>omx of {'xi': 5.813828885836524}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.17200368632041615</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx33" copyto="aerosim/plain/mach/omx33">
      <description>omx of {'xi': 7.567149314051423}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.1321501609784681</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx34" copyto="aerosim/plain/mach/omx34">
      <description>omx of {'xi': 0.5000873647540204}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>1.9996506020340532</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx35" copyto="aerosim/plain/mach/omx35">
      <description>omx of {'xi': 0.5000007712191329}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>1.9999969151282266</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx36" copyto="aerosim/plain/mach/omx36">
      <description>omx of {'xi': 6.224816590754622}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.16064730348605694</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx37" copyto="aerosim/plain/mach/omx37">
      <description>omx of {'xi': 0.5000019196783372}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>1.9999923213161326</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx38" copyto="aerosim/plain/mach/omx38">
      <description>omx of {'xi': 0.5000291982524931}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>1.9998832138099327</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx39" copyto="aerosim/plain/mach/omx39">
      <description>omx of {'xi': 5.831451198832161}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.17148390098853364</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/omx40" copyto="aerosim/plain/mach/omx40">
      <description>omx of {'xi': 3.4819623068073047}</description>
      <difference>
        <value>1.0</value>
        <exp>
          <quotient>
            <property>aerosim/plain/mach/lnmach0</property>
            <value>0.28719437830931727</value>
          </quotient>
        </exp>
      </difference>
    </function>
    <function name="aerosim/mach/hsub2" copyto="aerosim/plain/mach/hsub2">
      <description>hsub of {'h': 36.181866426289986}</description>
      <quotient>
        <value>1.0</value>
        <difference>
          <exp>
            <min>
              <quotient>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
                <value>0.013819077051168832</value>
              </quotient>
              <value>700.0</value>
            </min>
          </exp>
          <value>-1.0</value>
        </difference>
      </quotient>
    </function>
    <function name="aerosim/mach/hsub3" copyto="aerosim/plain/mach/hsub3">
      <description>hsub of {'h': 5.396583977613291}</description>
      <quotient>
        <value>1.0</value>
        <difference>
          <exp>
            <min>
              <quotient>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
                <value>0.09265120344168747</value>
              </quotient>
              <value>700.0</value>
            </min>
          </exp>
          <value>-1.0</value>
        </difference>
      </quotient>
    </function>
    <function name="aerosim/mach/hsub4" copyto="aerosim/plain/mach/hsub4">
      <description>hsub of {'h': 12.482514149725574}</description>
      <quotient>
        <value>1.0</value>
        <difference>
          <exp>
            <min>
              <quotient>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
                <value>0.040056033103795234</value>
              </quotient>
              <value>700.0</value>
            </min>
          </exp>
          <value>-1.0</value>
        </difference>
      </quotient>
    </function>
    <function name="aerosim/mach/hsub5" copyto="aerosim/plain/mach/hsub5">
      <description>hsub of {'h': 14.265264565813414}</description>
      <quotient>
        <value>1.0</value>
        <difference>
          <exp>
            <min>
              <quotient>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
                <value>0.035050173636333795</value>
              </quotient>
              <value>700.0</value>
            </min>
          </exp>
          <value>-1.0</value>
        </difference>
      </quotient>
    </function>
    <function name="aerosim/mach/hsub6" copyto="aerosim/plain/mach/hsub6">
      <description>hsub of {'h': 16.92882000507347}</description>
      <quotient>
        <value>1.0</value>
        <difference>
          <exp>
            <min>
              <quotient>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
                <value>0.029535431285237418</value>
              </quotient>
              <value>700.0</value>
            </min>
          </exp>
          <value>-1.0</value>
        </difference>
      </quotient>
    </function>
    <function name="aerosim/mach/hsub7" copyto="aerosim/plain/mach/hsub7">
      <description>hsub of {'h': 10.782030566609338}</description>
      <quotient>
        <value>1.0</value>
        <difference>
          <exp>
            <min>
              <quotient>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
                <value>0.046373454138447755</value>
              </quotient>
              <value>700.0</value>
            </min>
          </exp>
          <value>-1.0</value>
        </difference>
      </quotient>
    </function>
    <function name="aerosim/mach/hsub8" copyto="aerosim/plain/mach/hsub8">
      <description>hsub of {'h': 14.437341965262847}</description>
      <quotient>
        <value>1.0</value>
        <difference>
          <exp>
            <min>
              <quotient>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
                <value>0.03463241372290214</value>
              </quotient>
              <value>700.0</value>
            </min>
          </exp>
          <value>-1.0</value>
        </difference>
      </quotient>
    </function>
    <function name="aerosim/mach/hsub9" copyto="aerosim/plain/mach/hsub9">
      <description>hsub of {'h': 6.844368631100646}</description>
      <quotient>
        <value>1.0</value>
        <difference>
          <exp>
            <min>
              <quotient>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
                <value>0.07305275722993822</value>
              </quotient>
              <value>700.0</value>
            </min>
          </exp>
          <value>-1.0</value>
        </difference>
      </quotient>
    </function>
    <function name="aerosim/mach/hsub10" copyto="aerosim/plain/mach/hsub10">
      <description>hsub of {'h': 5.125810386905437}</description>
      <quotient>
        <value>1.0</value>
        <difference>
          <exp>
            <min>
              <quotient>
                <difference>
                  <property>velocities/mach</property>
                  <value>1.0</value>
                </difference>
                <value>0.0975455512902538</value>
              </quotient>
              <value>700.0</value>
            </min>
          </exp>
          <value>-1.0</value>
        </difference>
      </quotient>
    </function>
    <function name="aerosim/coeff/CD">
      <description>CD, Eq. 31</description>
      <sum>
        <product>
          <property>aerosim/plain/mach/hsub2</property>
          <quotient>
            <sqrt>
              <quotient>
                <difference>
                  <value>1.4437695591964517</value>
                  <quotient>
                    <property>aerosim/plain/mach/m2_0</property>
                    <value>-13002.308575235278</value>
                  </quotient>
                  <quotient>
                    <property>aerosim/plain/mach/m3_0</property>
                    <value>-7758.446587084431</value>
                  </quotient>
                </difference>
                <difference>
                  <product>
                    <property>aerosim/plain/mach/omx0</property>
                    <property>aerosim/plain/mach/omx0</property>
                  </product>
                  <value>-0.44376955919645167</value>
                </difference>
              </quotient>
            </sqrt>
            <value>16.602113888354367</value>
          </quotient>
          <property>aerosim/plain/basis/uu</property>
        </product>
        <product>
          <difference>
            <value>1.0</value>
            <property>aerosim/plain/mach/hsub2</property>
          </difference>
          <quotient>
            <difference>
              <value>-4.5478733058751315</value>
              <quotient>
                <exp>
                  <quotient>
                    <property>aerosim/plain/mach/lnmach0</property>
                    <value>580.9519329052931</value>
                  </quotient>
                </exp>
                <value>-0.1862886389817908</value>
              </quotient>
            </difference>
            <difference>
              <value>1.0</value>
              <quotient>
                <exp>
                  <quotient>
                    <property>aerosim/plain/mach/lnmach0</property>
                    <value>0.546060521364703</value>
                  </quotient>
                </exp>
                <value>-0.20000066890098303</value>
              </quotient>
            </difference>
          </quotient>
          <property>aerosim/plain/basis/uu</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub3</property>
          <quotient>
            <sqrt>
              <quotient>
                <difference>
                  <value>1.013585577593046</value>
                  <quotient>
                    <property>aerosim/plain/mach/m2_0</property>
                    <value>-38648.38896467895</value>
                  </quotient>
                  <quotient>
                    <property>aerosim/plain/mach/m3_0</property>
                    <value>-386.58445153730304</value>
                  </quotient>
                </difference>
                <difference>
                  <product>
                    <property>aerosim/plain/mach/omx1</property>
                    <property>aerosim/plain/mach/omx1</property>
                  </product>
                  <value>-0.013585577593046022</value>
                </difference>
              </quotient>
            </sqrt>
            <value>71.16578205242456</value>
          </quotient>
          <property>aerosim/plain/basis/uw</property>
        </product>
        <product>
          <difference>
            <value>1.0</value>
            <property>aerosim/plain/mach/hsub3</property>
          </difference>
          <quotient>
            <difference>
              <value>0.37468474150448583</value>
              <quotient>
                <exp>
                  <quotient>
                    <property>aerosim/plain/mach/lnmach0</property>
                    <value>1.2620616039495605</value>
                  </quotient>
                </exp>
                <value>1.475671782279149</value>
              </quotient>
            </difference>
            <difference>
              <value>1.0</value>
              <quotient>
                <exp>
                  <quotient>
                    <property>aerosim/plain/mach/lnmach0</property>
                    <value>0.16726098288511768</value>
                  </quotient>
                </exp>
                <value>-0.3882987705155999</value>
              </quotient>
            </difference>
          </quotient>
          <property>aerosim/plain/basis/uw</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub4</property>
          <quotient>
            <sqrt>
              <quotient>
                <difference>
                  <value>4.5243374333381166</value>
                  <quotient>
                    <property>aerosim/plain/mach/m2_0</property>
                    <value>-0.4137787374478182</value>
                  </quotient>
                  <quotient>
                    <property>aerosim/plain/mach/m3_0</property>
                    <value>-0.3672869030870063</value>
                  </quotient>
                </difference>
                <difference>
                  <product>
                    <property>aerosim/plain/mach/omx2</property>
                    <property>aerosim/plain/mach/omx2</property>
                  </product>
                  <value>-3.5243374333381166</value>
                </difference>
              </quotient>
            </sqrt>
            <value>0.2356899669407638</value>
          </quotient>
          <property>aerosim/plain/basis/ww</property>
        </product>
        <product>
          <difference>
            <value>1.0</value>
            <property>aerosim/plain/mach/hsub4</property>
          </difference>
          <quotient>
            <difference>
              <value>11.893444223955148</value>
              <quotient>
                <exp>
                  <quotient>
                    <property>aerosim/plain/mach/lnmach0</property>
                    <value>2322.0463127228113</value>
                  </quotient>
                </exp>
                <value>-0.08185188744184542</value>
              </quotient>
            </difference>
            <difference>
              <value>1.0</value>
              <quotient>
                <exp>
                  <quotient>
                    <property>aerosim/plain/mach/lnmach0</property>
                    <value>1.1272327299271785</value>
                  </quotient>
                </exp>
                <value>-0.24033244488851246</value>
              </quotient>
            </difference>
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
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx3</property>
                      <property>aerosim/plain/mach/omx3</property>
                    </product>
                    <value>-5.792258555458552</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/vv</property>
            </product>
            <product>
              <quotient>
                <value>43.28097180108985</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx4</property>
                      <property>aerosim/plain/mach/omx4</property>
                    </product>
                    <value>-539004845.3687803</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/de-rad</property>
            </product>
            <product>
              <quotient>
                <value>2.817709999549912e-06</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx5</property>
                      <property>aerosim/plain/mach/omx5</property>
                    </product>
                    <value>-268176778842.46844</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/de_alpha</property>
            </product>
            <product>
              <quotient>
                <value>73439.82944719998</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx6</property>
                      <property>aerosim/plain/mach/omx6</property>
                    </product>
                    <value>-26400977276.411278</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/de-rad</property>
              <property>aerosim/plain/controls/de-rad</property>
            </product>
            <product>
              <quotient>
                <value>9440145.98430793</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx7</property>
                      <property>aerosim/plain/mach/omx7</property>
                    </product>
                    <value>-1222446588331098.2</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/da2</property>
            </product>
            <product>
              <quotient>
                <value>32.98997955631099</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx8</property>
                      <property>aerosim/plain/mach/omx8</property>
                    </product>
                    <value>-30147.643071702125</value>
                  </difference>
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
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>1.2139902941610237</value>
                    </quotient>
                  </exp>
                  <value>-0.59287435477253</value>
                </difference>
              </quotient>
              <property>aerosim/plain/basis/vv</property>
            </product>
            <product>
              <quotient>
                <value>215281.0809185533</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>1.169826163869183</value>
                    </quotient>
                  </exp>
                  <value>-115479578.44344307</value>
                </difference>
              </quotient>
              <property>aerosim/plain/controls/de-rad</property>
            </product>
            <product>
              <quotient>
                <value>-3.425225006518488e-11</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>0.5726229169320253</value>
                    </quotient>
                  </exp>
                  <value>-3.171479749883452</value>
                </difference>
              </quotient>
              <property>aerosim/plain/basis/de_alpha</property>
            </product>
            <product>
              <quotient>
                <value>689705284.6034801</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>1.2752055499328712</value>
                    </quotient>
                  </exp>
                  <value>-1525955592.5476465</value>
                </difference>
              </quotient>
              <property>aerosim/plain/controls/de-rad</property>
              <property>aerosim/plain/controls/de-rad</property>
            </product>
            <product>
              <quotient>
                <value>574772895.9381555</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>0.2253449967357758</value>
                    </quotient>
                  </exp>
                  <value>-2128788501.666618</value>
                </difference>
              </quotient>
              <property>aerosim/plain/basis/da2</property>
            </product>
            <product>
              <quotient>
                <value>119112.68309847235</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>770.9515795348561</value>
                    </quotient>
                  </exp>
                  <value>-626908.7535270873</value>
                </difference>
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
        <quotient>
          <property>aerosim/plain/basis/up</property>
          <value>19.988451510846595</value>
        </quotient>
        <quotient>
          <property>aerosim/plain/basis/ur</property>
          <value>-2.1276595745164104</value>
        </quotient>
        <quotient>
          <property>aerosim/plain/basis/wp</property>
          <value>10.497778631764511</value>
        </quotient>
        <product>
          <property>aerosim/plain/mach/hsub0</property>
          <sum>
            <product>
              <quotient>
                <value>1.451859788029241</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx9</property>
                      <property>aerosim/plain/mach/omx9</property>
                    </product>
                    <value>-1.869362010415747</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/uv</property>
            </product>
            <product>
              <quotient>
                <value>0.26596091231742425</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx10</property>
                      <property>aerosim/plain/mach/omx10</property>
                    </product>
                    <value>-0.8363422653175623</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/vw</property>
            </product>
            <product>
              <quotient>
                <value>8145.221546166993</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx11</property>
                      <property>aerosim/plain/mach/omx11</property>
                    </product>
                    <value>-204767388947.85806</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/da-rad</property>
            </product>
            <product>
              <quotient>
                <value>-0.45929599897796386</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx12</property>
                      <property>aerosim/plain/mach/omx12</property>
                    </product>
                    <value>-1.9596686762612212</value>
                  </difference>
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
                <difference>
                  <property>aerosim/plain/mach/pow22</property>
                  <value>-50.66001329746098</value>
                </difference>
              </quotient>
              <property>aerosim/plain/basis/uv</property>
            </product>
            <product>
              <quotient>
                <value>4.750050103433089e+31</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>0.16672907869807368</value>
                    </quotient>
                  </exp>
                  <value>-1.710564491525047e+32</value>
                </difference>
              </quotient>
              <property>aerosim/plain/basis/vw</property>
            </product>
            <product>
              <quotient>
                <value>329327741.8123831</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>5.8300501116106345</value>
                    </quotient>
                  </exp>
                  <value>-18295985652.89289</value>
                </difference>
              </quotient>
              <property>aerosim/plain/controls/da-rad</property>
            </product>
            <product>
              <quotient>
                <value>-4.696890909747509</value>
                <difference>
                  <property>aerosim/plain/mach/pow22</property>
                  <value>-23.491521636883217</value>
                </difference>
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
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx13</property>
                      <property>aerosim/plain/mach/omx13</property>
                    </product>
                    <value>-0.0013246814053316045</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/dr_alpha</property>
            </product>
            <product>
              <quotient>
                <value>0.05262200373608537</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx14</property>
                      <property>aerosim/plain/mach/omx14</property>
                    </product>
                    <value>-13.25518978038659</value>
                  </difference>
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
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>0.17486359416455974</value>
                    </quotient>
                  </exp>
                  <value>-0.2801034261120869</value>
                </difference>
              </quotient>
              <property>aerosim/plain/basis/dr_alpha</property>
            </product>
            <product>
              <quotient>
                <value>0.03603806513984007</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>0.1682728038265855</value>
                    </quotient>
                  </exp>
                  <value>-0.27151611566530015</value>
                </difference>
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
          <difference>
            <value>0.24193271411889633</value>
            <quotient>
              <property>aerosim/plain/mach/hsup0</property>
              <value>61.6121069467532</value>
            </quotient>
          </difference>
          <property>aerosim/plain/basis/wq</property>
        </product>
        <product>
          <difference>
            <value>1.0</value>
            <quotient>
              <property>aerosim/plain/mach/hsup0</property>
              <value>2.5</value>
            </quotient>
          </difference>
          <property>aerosim/plain/basis/A2</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub5</property>
          <quotient>
            <sqrt>
              <quotient>
                <difference>
                  <value>24.467821484930113</value>
                  <quotient>
                    <property>aerosim/plain/mach/m2_0</property>
                    <value>-685.9315380037508</value>
                  </quotient>
                  <quotient>
                    <property>aerosim/plain/mach/m3_0</property>
                    <value>-20.477771997297868</value>
                  </quotient>
                </difference>
                <difference>
                  <product>
                    <property>aerosim/plain/mach/omx15</property>
                    <property>aerosim/plain/mach/omx15</property>
                  </product>
                  <value>-23.467821484930113</value>
                </difference>
              </quotient>
            </sqrt>
            <value>25.002823882166428</value>
          </quotient>
          <property>aerosim/plain/basis/uu</property>
        </product>
        <product>
          <difference>
            <value>1.0</value>
            <property>aerosim/plain/mach/hsub5</property>
          </difference>
          <quotient>
            <difference>
              <value>-1.0194554232608142</value>
              <quotient>
                <exp>
                  <quotient>
                    <property>aerosim/plain/mach/lnmach0</property>
                    <value>6.274400723968512</value>
                  </quotient>
                </exp>
                <value>-2.1267536755026817</value>
              </quotient>
            </difference>
            <difference>
              <value>1.0</value>
              <quotient>
                <exp>
                  <quotient>
                    <property>aerosim/plain/mach/lnmach0</property>
                    <value>0.8195766779189293</value>
                  </quotient>
                </exp>
                <value>-0.47003081451294293</value>
              </quotient>
            </difference>
          </quotient>
          <property>aerosim/plain/basis/uu</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub6</property>
          <quotient>
            <sqrt>
              <quotient>
                <difference>
                  <value>5.197475381969</value>
                  <quotient>
                    <property>aerosim/plain/mach/m2_0</property>
                    <value>-0.4277933849380069</value>
                  </quotient>
                  <quotient>
                    <property>aerosim/plain/mach/m3_0</property>
                    <value>-0.33333509396335753</value>
                  </quotient>
                </difference>
                <difference>
                  <product>
                    <property>aerosim/plain/mach/omx16</property>
                    <property>aerosim/plain/mach/omx16</property>
                  </product>
                  <value>-4.197475381969</value>
                </difference>
              </quotient>
            </sqrt>
            <value>0.21884303106790534</value>
          </quotient>
          <property>aerosim/plain/basis/uw</property>
        </product>
        <product>
          <difference>
            <value>1.0</value>
            <property>aerosim/plain/mach/hsub6</property>
          </difference>
          <quotient>
            <difference>
              <value>12.82774030239449</value>
              <quotient>
                <exp>
                  <quotient>
                    <property>aerosim/plain/mach/lnmach0</property>
                    <value>0.28112903416338453</value>
                  </quotient>
                </exp>
                <value>-0.11710767433159466</value>
              </quotient>
            </difference>
            <difference>
              <value>1.0</value>
              <quotient>
                <exp>
                  <quotient>
                    <property>aerosim/plain/mach/lnmach0</property>
                    <value>0.2865858840065766</value>
                  </quotient>
                </exp>
                <value>-0.3273949855641885</value>
              </quotient>
            </difference>
          </quotient>
          <property>aerosim/plain/basis/uw</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub7</property>
          <quotient>
            <sqrt>
              <quotient>
                <difference>
                  <value>1.0172385710584841</value>
                  <quotient>
                    <property>aerosim/plain/mach/m2_0</property>
                    <value>-432418.9987971838</value>
                  </quotient>
                  <quotient>
                    <property>aerosim/plain/mach/m3_0</property>
                    <value>-768770.5309915016</value>
                  </quotient>
                </difference>
                <difference>
                  <product>
                    <property>aerosim/plain/mach/omx17</property>
                    <property>aerosim/plain/mach/omx17</property>
                  </product>
                  <value>-0.0172385710584842</value>
                </difference>
              </quotient>
            </sqrt>
            <value>3.248036696539048</value>
          </quotient>
          <property>aerosim/plain/basis/ww</property>
        </product>
        <product>
          <difference>
            <value>1.0</value>
            <property>aerosim/plain/mach/hsub7</property>
          </difference>
          <quotient>
            <difference>
              <value>-30.548793312565206</value>
              <quotient>
                <exp>
                  <quotient>
                    <property>aerosim/plain/mach/lnmach0</property>
                    <value>1.1862348573476282</value>
                  </quotient>
                </exp>
                <value>-0.03500354849280716</value>
              </quotient>
            </difference>
            <difference>
              <value>1.0</value>
              <quotient>
                <exp>
                  <quotient>
                    <property>aerosim/plain/mach/lnmach0</property>
                    <value>0.16666666688291254</value>
                  </quotient>
                </exp>
                <value>-0.3608011212148027</value>
              </quotient>
            </difference>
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
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx18</property>
                      <property>aerosim/plain/mach/omx18</property>
                    </product>
                    <value>-1.3071888151538349e+29</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/vv</property>
            </product>
            <quotient>
              <property>aerosim/plain/basis/uq</property>
              <value>0.4150425964984544</value>
            </quotient>
            <product>
              <quotient>
                <value>2.7698300090662604</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx19</property>
                      <property>aerosim/plain/mach/omx19</property>
                    </product>
                    <value>-1.9445084254748253</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/de-rad</property>
            </product>
            <product>
              <quotient>
                <value>-0.9399758443860814</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx20</property>
                      <property>aerosim/plain/mach/omx20</property>
                    </product>
                    <value>-2.339436288594376</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/de_alpha</property>
            </product>
            <product>
              <quotient>
                <value>-2.0566881460073945</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx21</property>
                      <property>aerosim/plain/mach/omx21</property>
                    </product>
                    <value>-23.05734521201812</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/de3</property>
            </product>
            <product>
              <quotient>
                <value>-1593195.7567403114</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx22</property>
                      <property>aerosim/plain/mach/omx22</property>
                    </product>
                    <value>-78341750533644.3</value>
                  </difference>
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
                <difference>
                  <property>aerosim/plain/mach/pow22</property>
                  <value>-16.208184594107937</value>
                </difference>
              </quotient>
              <property>aerosim/plain/basis/vv</property>
            </product>
            <product>
              <quotient>
                <value>4.64015865098126</value>
                <difference>
                  <property>aerosim/plain/mach/m2_0</property>
                  <value>-1.8181818181818181</value>
                </difference>
              </quotient>
              <property>aerosim/plain/basis/uq</property>
            </product>
            <product>
              <quotient>
                <value>28.361010024046262</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>0.16666666667625793</value>
                    </quotient>
                  </exp>
                  <value>-23.7248383635717</value>
                </difference>
              </quotient>
              <property>aerosim/plain/controls/de-rad</property>
            </product>
            <product>
              <quotient>
                <value>-0.6414880123504269</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>0.7921509054297743</value>
                    </quotient>
                  </exp>
                  <value>-0.66505983481004</value>
                </difference>
              </quotient>
              <property>aerosim/plain/basis/de_alpha</property>
            </product>
            <product>
              <quotient>
                <value>-0.6747734393263023</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>0.1861338557411316</value>
                    </quotient>
                  </exp>
                  <value>-0.3342166013605124</value>
                </difference>
              </quotient>
              <property>aerosim/plain/basis/de3</property>
            </product>
            <product>
              <quotient>
                <value>-9.880488966224588e+21</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>855.700015326666</value>
                    </quotient>
                  </exp>
                  <value>-5.48916053645645e+22</value>
                </difference>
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
          <difference>
            <value>-0.029466481950133086</value>
            <quotient>
              <property>aerosim/plain/mach/hsup0</property>
              <value>-88.55777548067466</value>
            </quotient>
          </difference>
          <property>aerosim/plain/basis/up</property>
        </product>
        <quotient>
          <property>aerosim/plain/basis/ur</property>
          <value>105.20237637676678</value>
        </quotient>
        <product>
          <difference>
            <value>-0.003400687734439477</value>
            <quotient>
              <property>aerosim/plain/mach/hsup1</property>
              <value>-511.17390848074996</value>
            </quotient>
          </difference>
          <property>aerosim/plain/basis/wp</property>
        </product>
        <quotient>
          <property>aerosim/plain/basis/wr</property>
          <value>50.002332311846786</value>
        </quotient>
        <product>
          <property>aerosim/plain/mach/hsub0</property>
          <sum>
            <product>
              <quotient>
                <value>-0.07124501627361117</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx23</property>
                      <property>aerosim/plain/mach/omx23</property>
                    </product>
                    <value>-1.8724801058955174</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/uv</property>
            </product>
            <product>
              <quotient>
                <value>-0.07158042697875816</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx10</property>
                      <property>aerosim/plain/mach/omx10</property>
                    </product>
                    <value>-2.5900067068875594</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/vw</property>
            </product>
            <product>
              <quotient>
                <value>-0.09048986395712139</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx24</property>
                      <property>aerosim/plain/mach/omx24</property>
                    </product>
                    <value>-1.8886137969053918</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/da-rad</property>
            </product>
            <product>
              <quotient>
                <value>0.07590947883250661</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx25</property>
                      <property>aerosim/plain/mach/omx25</property>
                    </product>
                    <value>-2.1875945373780463</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/da-rad</property>
              <property>aero/alpha-rad</property>
            </product>
            <product>
              <quotient>
                <value>0.08980516823987218</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx26</property>
                      <property>aerosim/plain/mach/omx26</property>
                    </product>
                    <value>-21.44652163589346</value>
                  </difference>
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
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx27</property>
                      <property>aerosim/plain/mach/omx27</property>
                    </product>
                    <value>-14685.8252861886</value>
                  </difference>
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
                <difference>
                  <property>aerosim/plain/mach/pow22</property>
                  <value>-50.64188432781616</value>
                </difference>
              </quotient>
              <property>aerosim/plain/basis/uv</property>
            </product>
            <product>
              <quotient>
                <value>-1.3998768817938153e+32</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>0.16883067382482986</value>
                    </quotient>
                  </exp>
                  <value>-3.1972189874651346e+33</value>
                </difference>
              </quotient>
              <property>aerosim/plain/basis/vw</property>
            </product>
            <product>
              <quotient>
                <value>-0.8355158407286861</value>
                <difference>
                  <property>aerosim/plain/mach/pow22</property>
                  <value>-20.892815765907525</value>
                </difference>
              </quotient>
              <property>aerosim/plain/controls/da-rad</property>
            </product>
            <product>
              <quotient>
                <value>0.04706537018458818</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>1.0843106958655384</value>
                    </quotient>
                  </exp>
                  <value>-0.5134082648677495</value>
                </difference>
              </quotient>
              <property>aerosim/plain/controls/da-rad</property>
              <property>aero/alpha-rad</property>
            </product>
            <product>
              <quotient>
                <value>0.03185593312468102</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>0.43939951106189534</value>
                    </quotient>
                  </exp>
                  <value>-0.2869353507142173</value>
                </difference>
              </quotient>
              <property>aerosim/plain/controls/da-rad</property>
              <abs>
                <property>aerosim/plain/controls/da-rad</property>
              </abs>
            </product>
            <product>
              <quotient>
                <value>4.808626276365496</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>469.0266711882614</value>
                    </quotient>
                  </exp>
                  <value>-1716.3849435274594</value>
                </difference>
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
          <difference>
            <value>-0.393140656391917</value>
            <quotient>
              <property>aerosim/plain/mach/hsup0</property>
              <value>-37.915159574758384</value>
            </quotient>
          </difference>
          <property>aerosim/plain/basis/wq</property>
        </product>
        <product>
          <difference>
            <value>-1.0</value>
            <quotient>
              <property>aerosim/plain/mach/hsup0</property>
              <value>-5.000000000000001</value>
            </quotient>
          </difference>
          <property>aerosim/plain/basis/A2</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub8</property>
          <quotient>
            <sqrt>
              <quotient>
                <difference>
                  <value>15067.602161370802</value>
                  <quotient>
                    <property>aerosim/plain/mach/m2_0</property>
                    <value>-10.842583491110632</value>
                  </quotient>
                  <quotient>
                    <property>aerosim/plain/mach/m3_0</property>
                    <value>-8.812516258452385</value>
                  </quotient>
                </difference>
                <difference>
                  <product>
                    <property>aerosim/plain/mach/omx28</property>
                    <property>aerosim/plain/mach/omx28</property>
                  </product>
                  <value>-15066.602161370802</value>
                </difference>
              </quotient>
            </sqrt>
            <value>-50.065669176139345</value>
          </quotient>
          <property>aerosim/plain/basis/uu</property>
        </product>
        <product>
          <difference>
            <value>1.0</value>
            <property>aerosim/plain/mach/hsub8</property>
          </difference>
          <quotient>
            <difference>
              <value>-0.05787737438352797</value>
              <quotient>
                <exp>
                  <quotient>
                    <property>aerosim/plain/mach/lnmach0</property>
                    <value>2.158274911257681</value>
                  </quotient>
                </exp>
                <value>15.373008288913686</value>
              </quotient>
            </difference>
            <difference>
              <value>1.0</value>
              <quotient>
                <exp>
                  <quotient>
                    <property>aerosim/plain/mach/lnmach0</property>
                    <value>6978.768568469659</value>
                  </quotient>
                </exp>
                <value>-0.7900004122158107</value>
              </quotient>
            </difference>
          </quotient>
          <property>aerosim/plain/basis/uu</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub9</property>
          <quotient>
            <sqrt>
              <quotient>
                <difference>
                  <value>2.0066911527434685</value>
                  <quotient>
                    <property>aerosim/plain/mach/m2_0</property>
                    <value>-322.6369217719339</value>
                  </quotient>
                  <quotient>
                    <property>aerosim/plain/mach/m3_0</property>
                    <value>-6.779276025737198</value>
                  </quotient>
                </difference>
                <difference>
                  <product>
                    <property>aerosim/plain/mach/omx29</property>
                    <property>aerosim/plain/mach/omx29</property>
                  </product>
                  <value>-1.0066911527434683</value>
                </difference>
              </quotient>
            </sqrt>
            <value>19.864139505493416</value>
          </quotient>
          <property>aerosim/plain/basis/uw</property>
        </product>
        <product>
          <difference>
            <value>1.0</value>
            <property>aerosim/plain/mach/hsub9</property>
          </difference>
          <quotient>
            <difference>
              <value>-0.19585340399247902</value>
              <quotient>
                <exp>
                  <quotient>
                    <property>aerosim/plain/mach/lnmach0</property>
                    <value>2266.993842697262</value>
                  </quotient>
                </exp>
                <value>7.60809834384278</value>
              </quotient>
            </difference>
            <difference>
              <value>1.0</value>
              <quotient>
                <exp>
                  <quotient>
                    <property>aerosim/plain/mach/lnmach0</property>
                    <value>0.4913451930291181</value>
                  </quotient>
                </exp>
                <value>-2.6783656362014385</value>
              </quotient>
            </difference>
          </quotient>
          <property>aerosim/plain/basis/uw</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub10</property>
          <quotient>
            <sqrt>
              <quotient>
                <difference>
                  <value>1.2255327922284827</value>
                  <quotient>
                    <property>aerosim/plain/mach/m2_0</property>
                    <value>-11903593.304390438</value>
                  </quotient>
                  <quotient>
                    <property>aerosim/plain/mach/m3_0</property>
                    <value>-177109828.36769032</value>
                  </quotient>
                </difference>
                <difference>
                  <product>
                    <property>aerosim/plain/mach/omx30</property>
                    <property>aerosim/plain/mach/omx30</property>
                  </product>
                  <value>-0.2255327922284827</value>
                </difference>
              </quotient>
            </sqrt>
            <value>-11.864047031555677</value>
          </quotient>
          <property>aerosim/plain/basis/ww</property>
        </product>
        <product>
          <difference>
            <value>1.0</value>
            <property>aerosim/plain/mach/hsub10</property>
          </difference>
          <quotient>
            <difference>
              <value>-0.023437549839637226</value>
              <quotient>
                <exp>
                  <quotient>
                    <property>aerosim/plain/mach/lnmach0</property>
                    <value>0.4108830280594228</value>
                  </quotient>
                </exp>
                <value>8.534497935766554</value>
              </quotient>
            </difference>
            <difference>
              <value>1.0</value>
              <quotient>
                <exp>
                  <quotient>
                    <property>aerosim/plain/mach/lnmach0</property>
                    <value>42.11910963775</value>
                  </quotient>
                </exp>
                <value>-1.1180440920823302</value>
              </quotient>
            </difference>
          </quotient>
          <property>aerosim/plain/basis/ww</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub1</property>
          <quotient>
            <value>-177039.04347411348</value>
            <sqrt>
              <difference>
                <product>
                  <property>aerosim/plain/mach/omx31</property>
                  <property>aerosim/plain/mach/omx31</property>
                </product>
                <value>-127227362530857.33</value>
              </difference>
            </sqrt>
          </quotient>
          <property>aerosim/plain/basis/vv</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsup1</property>
          <quotient>
            <value>-194762500.53305766</value>
            <difference>
              <exp>
                <quotient>
                  <property>aerosim/plain/mach/lnmach0</property>
                  <value>103.80259062606522</value>
                </quotient>
              </exp>
              <value>-2470754946.775315</value>
            </difference>
          </quotient>
          <property>aerosim/plain/basis/vv</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub0</property>
          <sum>
            <quotient>
              <property>aerosim/plain/basis/uq</property>
              <value>-0.2554108286104322</value>
            </quotient>
            <product>
              <quotient>
                <value>-2.1984660595029313</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx32</property>
                      <property>aerosim/plain/mach/omx32</property>
                    </product>
                    <value>-1.9321072697113857</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/de-rad</property>
            </product>
            <product>
              <quotient>
                <value>1.1095871446026004</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx33</property>
                      <property>aerosim/plain/mach/omx33</property>
                    </product>
                    <value>-6.309539313245572</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/de_alpha</property>
            </product>
            <product>
              <quotient>
                <value>26535.303140281314</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx34</property>
                      <property>aerosim/plain/mach/omx34</property>
                    </product>
                    <value>-6187851601.45711</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/de3</property>
            </product>
            <product>
              <quotient>
                <value>1.2257149195884722</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx35</property>
                      <property>aerosim/plain/mach/omx35</property>
                    </product>
                    <value>-600.8918725298199</value>
                  </difference>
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
                <difference>
                  <property>aerosim/plain/mach/m2_0</property>
                  <value>-1.8181818181818181</value>
                </difference>
              </quotient>
              <property>aerosim/plain/basis/uq</property>
            </product>
            <product>
              <quotient>
                <value>-22.54084959851636</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>0.16666666667069344</value>
                    </quotient>
                  </exp>
                  <value>-23.70492240012118</value>
                </difference>
              </quotient>
              <property>aerosim/plain/controls/de-rad</property>
            </product>
            <product>
              <quotient>
                <value>1.1042789467008944</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>1.965523619473492</value>
                    </quotient>
                  </exp>
                  <value>-1.9143956855053539</value>
                </difference>
              </quotient>
              <property>aerosim/plain/basis/de_alpha</property>
            </product>
            <product>
              <quotient>
                <value>0.5414364594149114</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>0.17345391625498086</value>
                    </quotient>
                  </exp>
                  <value>-0.26880516326441983</value>
                </difference>
              </quotient>
              <property>aerosim/plain/basis/de3</property>
            </product>
            <product>
              <quotient>
                <value>159.92512428876944</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>14.288448394136779</value>
                    </quotient>
                  </exp>
                  <value>-3197.5506822842485</value>
                </difference>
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
        <quotient>
          <property>aerosim/plain/basis/up</property>
          <value>-208.21303657725886</value>
        </quotient>
        <product>
          <difference>
            <value>-0.03962733779367796</value>
            <quotient>
              <property>aerosim/plain/mach/hsup0</property>
              <value>-65.85065357247744</value>
            </quotient>
          </difference>
          <property>aerosim/plain/basis/ur</property>
        </product>
        <quotient>
          <property>aerosim/plain/basis/wp</property>
          <value>-99.9521048331171</value>
        </quotient>
        <product>
          <difference>
            <value>-0.004573338677144973</value>
            <quotient>
              <property>aerosim/plain/mach/hsup1</property>
              <value>-380.10367559553134</value>
            </quotient>
          </difference>
          <property>aerosim/plain/basis/wr</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsub0</property>
          <sum>
            <product>
              <quotient>
                <value>0.07067656879915034</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx36</property>
                      <property>aerosim/plain/mach/omx36</property>
                    </product>
                    <value>-1.8396474628116792</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/uv</property>
            </product>
            <product>
              <quotient>
                <value>-4009481987982476.0</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx37</property>
                      <property>aerosim/plain/mach/omx37</property>
                    </product>
                    <value>-7.260823332025769e+33</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/basis/vw</property>
            </product>
            <product>
              <quotient>
                <value>0.11597799869671847</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx38</property>
                      <property>aerosim/plain/mach/omx38</property>
                    </product>
                    <value>-1715.5234044868514</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/da-rad</property>
            </product>
            <product>
              <quotient>
                <value>-0.06312019947863091</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx39</property>
                      <property>aerosim/plain/mach/omx39</property>
                    </product>
                    <value>-1.9089955837376367</value>
                  </difference>
                </sqrt>
              </quotient>
              <property>aerosim/plain/controls/dr-rad</property>
            </product>
            <product>
              <quotient>
                <value>0.0540721094341025</value>
                <sqrt>
                  <difference>
                    <product>
                      <property>aerosim/plain/mach/omx26</property>
                      <property>aerosim/plain/mach/omx26</property>
                    </product>
                    <value>-23.529988227735053</value>
                  </difference>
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
                <difference>
                  <property>aerosim/plain/mach/pow22</property>
                  <value>-47.557642427704046</value>
                </difference>
              </quotient>
              <property>aerosim/plain/basis/uv</property>
            </product>
            <product>
              <quotient>
                <value>-0.06455646005020041</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>7.841650163916083</value>
                    </quotient>
                  </exp>
                  <value>-0.3504000828065763</value>
                </difference>
              </quotient>
              <property>aerosim/plain/basis/vw</property>
            </product>
            <product>
              <quotient>
                <value>17.207120004856876</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>3.919877424206694</value>
                    </quotient>
                  </exp>
                  <value>-6144.465252481776</value>
                </difference>
              </quotient>
              <property>aerosim/plain/controls/da-rad</property>
            </product>
            <product>
              <quotient>
                <value>-0.5906755312724985</value>
                <difference>
                  <property>aerosim/plain/mach/pow22</property>
                  <value>-21.285408316509965</value>
                </difference>
              </quotient>
              <property>aerosim/plain/controls/dr-rad</property>
            </product>
            <product>
              <quotient>
                <value>0.016891533025738373</value>
                <difference>
                  <exp>
                    <quotient>
                      <property>aerosim/plain/mach/lnmach0</property>
                      <value>0.5044396351104093</value>
                    </quotient>
                  </exp>
                  <value>-0.28210095166066307</value>
                </difference>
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
              <difference>
                <product>
                  <property>aerosim/plain/mach/omx40</property>
                  <property>aerosim/plain/mach/omx40</property>
                </product>
                <value>-0.1798124104997189</value>
              </difference>
            </sqrt>
          </quotient>
          <property>aerosim/plain/basis/dr_alpha</property>
        </product>
        <product>
          <property>aerosim/plain/mach/hsup1</property>
          <quotient>
            <value>0.0068430244166195085</value>
            <difference>
              <exp>
                <quotient>
                  <property>aerosim/plain/mach/lnmach0</property>
                  <value>307.8142716379072</value>
                </quotient>
              </exp>
              <value>-148.81769789667783</value>
            </difference>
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
