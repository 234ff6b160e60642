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
    <property value="1.0">aerosim/fcs-execute</property>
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
    <function name="aerosim/basis/cos-alpha">
      <cos>
        <property>aero/alpha-rad</property>
      </cos>
    </function>
    <function name="aerosim/basis/sin-alpha">
      <sin>
        <property>aero/alpha-rad</property>
      </sin>
    </function>
    <function name="aerosim/basis/cos-beta">
      <cos>
        <property>aero/beta-rad</property>
      </cos>
    </function>
    <function name="aerosim/basis/sin-beta">
      <sin>
        <property>aero/beta-rad</property>
      </sin>
    </function>
    <function name="aerosim/basis/cacb">
      <product>
        <property>aerosim/basis/cos-alpha</property>
        <property>aerosim/basis/cos-beta</property>
      </product>
    </function>
    <function name="aerosim/basis/sacb">
      <product>
        <property>aerosim/basis/sin-alpha</property>
        <property>aerosim/basis/cos-beta</property>
      </product>
    </function>
    <function name="aerosim/basis/casb">
      <product>
        <property>aerosim/basis/cos-alpha</property>
        <property>aerosim/basis/sin-beta</property>
      </product>
    </function>
    <function name="aerosim/basis/sasb">
      <product>
        <property>aerosim/basis/sin-alpha</property>
        <property>aerosim/basis/sin-beta</property>
      </product>
    </function>
    <function name="aerosim/basis/uu">
      <product>
        <property>aerosim/basis/cacb</property>
        <property>aerosim/basis/cacb</property>
      </product>
    </function>
    <function name="aerosim/basis/uw">
      <product>
        <property>aerosim/basis/cacb</property>
        <property>aerosim/basis/sacb</property>
      </product>
    </function>
    <function name="aerosim/basis/ww">
      <product>
        <property>aerosim/basis/sacb</property>
        <property>aerosim/basis/sacb</property>
      </product>
    </function>
    <function name="aerosim/basis/vv">
      <product>
        <property>aerosim/basis/sin-beta</property>
        <property>aerosim/basis/sin-beta</property>
      </product>
    </function>
    <function name="aerosim/basis/uq">
      <product>
        <property>aerosim/basis/cacb</property>
        <property>aerosim/state/q-hat</property>
      </product>
    </function>
    <function name="aerosim/basis/wq">
      <product>
        <property>aerosim/basis/sacb</property>
        <property>aerosim/state/q-hat</property>
      </product>
    </function>
    <function name="aerosim/basis/uv">
      <product>
        <property>aerosim/basis/casb</property>
        <property>aerosim/basis/cos-beta</property>
      </product>
    </function>
    <function name="aerosim/basis/vw">
      <product>
        <property>aerosim/basis/sasb</property>
        <property>aerosim/basis/cos-beta</property>
      </product>
    </function>
    <function name="aerosim/basis/up">
      <product>
        <property>aerosim/basis/cacb</property>
        <property>aerosim/state/p-hat</property>
      </product>
    </function>
    <function name="aerosim/basis/ur">
      <product>
        <property>aerosim/basis/cacb</property>
        <property>aerosim/state/r-hat</property>
      </product>
    </function>
    <function name="aerosim/basis/wp">
      <product>
        <property>aerosim/basis/sacb</property>
        <property>aerosim/state/p-hat</property>
      </product>
    </function>
    <function name="aerosim/basis/wr">
      <product>
        <property>aerosim/basis/sacb</property>
        <property>aerosim/state/r-hat</property>
      </product>
    </function>
    <function name="aerosim/basis/A2">
      <product>
        <property>aerosim/basis/cacb</property>
        <property>aerosim/state/alphadot-hat</property>
      </product>
    </function>
    <function name="aerosim/basis/de_alpha">
      <product>
        <property>aerosim/controls/de-rad</property>
        <property>aero/alpha-rad</property>
      </product>
    </function>
    <function name="aerosim/basis/de3">
      <product>
        <property>aerosim/controls/de-rad</property>
        <property>aerosim/controls/de-rad</property>
        <property>aerosim/controls/de-rad</property>
      </product>
    </function>
    <function name="aerosim/basis/da2">
      <product>
        <property>aerosim/controls/da-rad</property>
        <property>aerosim/controls/da-rad</property>
      </product>
    </function>
    <function name="aerosim/basis/dr_alpha">
      <product>
        <property>aerosim/controls/dr-rad</property>
        <property>aero/alpha-rad</property>
      </product>
    </function>
    <function name="aerosim/basis/dr_absdr">
      <product>
        <property>aerosim/controls/dr-rad</property>
        <abs>
          <property>aerosim/controls/dr-rad</property>
        </abs>
      </product>
    </function>
    <function name="aerosim/mach/e0">
      <description>e of {'h': 36.181866426289986}</description>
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
    </function>
    <function name="aerosim/mach/hsub0">
      <description>hsub of {'h': 36.181866426289986}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <property>aerosim/mach/e0</property>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsup0">
      <description>hsup of {'h': 36.181866426289986}</description>
      <product>
        <property>aerosim/mach/e0</property>
        <property>aerosim/mach/hsub0</property>
      </product>
    </function>
    <function name="aerosim/mach/m2_0">
      <description>m2_ of {}</description>
      <product>
        <property>velocities/mach</property>
        <property>velocities/mach</property>
      </product>
    </function>
    <function name="aerosim/mach/m3_0">
      <description>m3_ of {}</description>
      <product>
        <property>aerosim/mach/m2_0</property>
        <property>velocities/mach</property>
      </product>
    </function>
    <function name="aerosim/mach/lnmach0">
      <description>lnmach of {}</description>
      <ln>
        <max>
          <property>velocities/mach</property>
          <value>1e-12</value>
        </max>
      </ln>
    </function>
    <function name="aerosim/mach/pow0">
      <description>pow of {'y': 11.999999772371797}</description>
      <exp>
        <product>
          <value>11.999999772371797</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub0">
      <description>sub of {'m': 2.8117960641805, 'eps': 1.2477894999516983, 'h1': 7.69094191399703e-05, 'h2': 0.00012889178120588092, 'xi': 11.999999772371797}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>1.2477894999516983</value>
            <product>
              <value>2.8117960641805</value>
              <sum>
                <value>1.0</value>
                <product>
                  <value>7.69094191399703e-05</value>
                  <property>aerosim/mach/m2_0</property>
                </product>
                <product>
                  <value>0.00012889178120588092</value>
                  <property>aerosim/mach/m3_0</property>
                </product>
              </sum>
            </product>
          </sum>
          <sum>
            <value>1.2477894999516983</value>
            <product>
              <value>2.8117960641805</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow0</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow0</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow1">
      <description>pow of {'y': 0.0017213128029354885}</description>
      <exp>
        <product>
          <value>0.0017213128029354885</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/pow2">
      <description>pow of {'y': 1.831298841199545}</description>
      <exp>
        <product>
          <value>1.831298841199545</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup0">
      <description>sup of {'g1': -1.1803349654569408, 'y1': 0.0017213128029354885, 'g2': 4.999983277531353, 'y2': 1.831298841199545}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>-1.1803349654569408</value>
            <property>aerosim/mach/pow1</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>4.999983277531353</value>
            <property>aerosim/mach/pow2</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/e1">
      <description>e of {'h': 5.396583977613291}</description>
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
    </function>
    <function name="aerosim/mach/hsub1">
      <description>hsub of {'h': 5.396583977613291}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <property>aerosim/mach/e1</property>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsup1">
      <description>hsup of {'h': 5.396583977613291}</description>
      <product>
        <property>aerosim/mach/e1</property>
        <property>aerosim/mach/hsub1</property>
      </product>
    </function>
    <function name="aerosim/mach/pow3">
      <description>pow of {'y': 4.052519125054479}</description>
      <exp>
        <product>
          <value>4.052519125054479</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub1">
      <description>sub of {'m': 4.94827112066806, 'eps': 0.06722512126126472, 'h1': 2.587429972602241e-05, 'h2': 0.002586756906604419, 'xi': 4.052519125054479}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>0.06722512126126472</value>
            <product>
              <value>4.94827112066806</value>
              <sum>
                <value>1.0</value>
                <product>
                  <value>2.587429972602241e-05</value>
                  <property>aerosim/mach/m2_0</property>
                </product>
                <product>
                  <value>0.002586756906604419</value>
                  <property>aerosim/mach/m3_0</property>
                </product>
              </sum>
            </product>
          </sum>
          <sum>
            <value>0.06722512126126472</value>
            <product>
              <value>4.94827112066806</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow3</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow3</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow4">
      <description>pow of {'y': 0.792354348528272}</description>
      <exp>
        <product>
          <value>0.792354348528272</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/pow5">
      <description>pow of {'y': 5.978680638788574}</description>
      <exp>
        <product>
          <value>5.978680638788574</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup1">
      <description>sup of {'g1': -1.8086070515017254, 'y1': 0.792354348528272, 'g2': 2.5753365087202225, 'y2': 5.978680638788574}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>-1.8086070515017254</value>
            <property>aerosim/mach/pow4</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>2.5753365087202225</value>
            <property>aerosim/mach/pow5</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/e2">
      <description>e of {'h': 12.482514149725574}</description>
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
    </function>
    <function name="aerosim/mach/hsub2">
      <description>hsub of {'h': 12.482514149725574}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <property>aerosim/mach/e2</property>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsup2">
      <description>hsup of {'h': 12.482514149725574}</description>
      <product>
        <property>aerosim/mach/e2</property>
        <property>aerosim/mach/hsub2</property>
      </product>
    </function>
    <function name="aerosim/mach/pow6">
      <description>pow of {'y': 9.464848726880266}</description>
      <exp>
        <product>
          <value>9.464848726880266</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub2">
      <description>sub of {'m': 0.9480330275767787, 'eps': 3.341188287129708, 'h1': 2.4167505710128725, 'h2': 2.722667189042433, 'xi': 9.464848726880266}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>3.341188287129708</value>
            <product>
              <value>0.9480330275767787</value>
              <sum>
                <value>1.0</value>
                <product>
                  <value>2.4167505710128725</value>
                  <property>aerosim/mach/m2_0</property>
                </product>
                <product>
                  <value>2.722667189042433</value>
                  <property>aerosim/mach/m3_0</property>
                </product>
              </sum>
            </product>
          </sum>
          <sum>
            <value>3.341188287129708</value>
            <product>
              <value>0.9480330275767787</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow6</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow6</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow7">
      <description>pow of {'y': 0.0004306546318739908}</description>
      <exp>
        <product>
          <value>0.0004306546318739908</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/pow8">
      <description>pow of {'y': 0.8871282508489636}</description>
      <exp>
        <product>
          <value>0.8871282508489636</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup2">
      <description>sup of {'g1': 1.0272204609472149, 'y1': 0.0004306546318739908, 'g2': 4.160903037722971, 'y2': 0.8871282508489636}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>1.0272204609472149</value>
            <property>aerosim/mach/pow7</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>4.160903037722971</value>
            <property>aerosim/mach/pow8</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/e3">
      <description>e of {'h': 8.0}</description>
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
    </function>
    <function name="aerosim/mach/hsub3">
      <description>hsub of {'h': 8.0}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <property>aerosim/mach/e3</property>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsup3">
      <description>hsup of {'h': 8.0}</description>
      <product>
        <property>aerosim/mach/e3</property>
        <property>aerosim/mach/hsub3</property>
      </product>
    </function>
    <function name="aerosim/mach/pow9">
      <description>pow of {'y': 10.741646995870424}</description>
      <exp>
        <product>
          <value>10.741646995870424</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub3">
      <description>sub of {'m': 0.6684612096637218, 'eps': 3.8719001606668657, 'h1': 0.0, 'h2': 0.0, 'xi': 10.741646995870424}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>3.8719001606668657</value>
            <product>
              <value>0.6684612096637218</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>3.8719001606668657</value>
            <product>
              <value>0.6684612096637218</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow9</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow9</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow10">
      <description>pow of {'y': 0.823729814653164}</description>
      <exp>
        <product>
          <value>0.823729814653164</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup3">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 1.6866980194879118, 'y2': 0.823729814653164}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>1.6866980194879118</value>
            <property>aerosim/mach/pow10</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow11">
      <description>pow of {'y': 1.3448435606733125}</description>
      <exp>
        <product>
          <value>1.3448435606733125</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub4">
      <description>sub of {'m': 1.846034550581007e-08, 'eps': 9.950215674813414, 'h1': 0.0, 'h2': 0.0, 'xi': 1.3448435606733125}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>9.950215674813414</value>
            <product>
              <value>1.846034550581007e-08</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>9.950215674813414</value>
            <product>
              <value>1.846034550581007e-08</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow11</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow11</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow12">
      <description>pow of {'y': 0.8548278632207323}</description>
      <exp>
        <product>
          <value>0.8548278632207323</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup4">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 8.659539751348823e-09, 'y2': 0.8548278632207323}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>8.659539751348823e-09</value>
            <property>aerosim/mach/pow12</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow13">
      <description>pow of {'y': 0.859367416085929}</description>
      <exp>
        <product>
          <value>0.859367416085929</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub5">
      <description>sub of {'m': 2.9711408288782076e-11, 'eps': 7.967909769758995, 'h1': 0.0, 'h2': 0.0, 'xi': 0.859367416085929}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>7.967909769758995</value>
            <product>
              <value>2.9711408288782076e-11</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>7.967909769758995</value>
            <product>
              <value>2.9711408288782076e-11</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow13</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow13</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow14">
      <description>pow of {'y': 1.74634994589067}</description>
      <exp>
        <product>
          <value>1.74634994589067</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup5">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 0.31531022704362177, 'y2': 1.74634994589067}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.31531022704362177</value>
            <property>aerosim/mach/pow14</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow15">
      <description>pow of {'y': 9.091628031752215}</description>
      <exp>
        <product>
          <value>9.091628031752215</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub6">
      <description>sub of {'m': 2.178080618562755e-10, 'eps': 5.750345691686712, 'h1': 0.0, 'h2': 0.0, 'xi': 9.091628031752215}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>5.750345691686712</value>
            <product>
              <value>2.178080618562755e-10</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>5.750345691686712</value>
            <product>
              <value>2.178080618562755e-10</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow15</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow15</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow16">
      <description>pow of {'y': 0.7841873022373856}</description>
      <exp>
        <product>
          <value>0.7841873022373856</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup6">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 6.553270651411673e-10, 'y2': 0.7841873022373856}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>6.553270651411673e-10</value>
            <property>aerosim/mach/pow16</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow17">
      <description>pow of {'y': 0.5000579540031997}</description>
      <exp>
        <product>
          <value>0.5000579540031997</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub7">
      <description>sub of {'m': 4.6819168127544884e-15, 'eps': 5.723393234601734, 'h1': 0.0, 'h2': 0.0, 'xi': 0.5000579540031997}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>5.723393234601734</value>
            <product>
              <value>4.6819168127544884e-15</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>5.723393234601734</value>
            <product>
              <value>4.6819168127544884e-15</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow17</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow17</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow18">
      <description>pow of {'y': 4.437640127295713}</description>
      <exp>
        <product>
          <value>4.437640127295713</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup7">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 4.697507522316589e-10, 'y2': 4.437640127295713}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>4.697507522316589e-10</value>
            <property>aerosim/mach/pow18</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow19">
      <description>pow of {'y': 1.418639457420519}</description>
      <exp>
        <product>
          <value>1.418639457420519</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub8">
      <description>sub of {'m': 0.0002311072640310731, 'eps': 6.967339307286415, 'h1': 0.0, 'h2': 0.0, 'xi': 1.418639457420519}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>6.967339307286415</value>
            <product>
              <value>0.0002311072640310731</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>6.967339307286415</value>
            <product>
              <value>0.0002311072640310731</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow19</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow19</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow20">
      <description>pow of {'y': 0.0012970983217951734}</description>
      <exp>
        <product>
          <value>0.0012970983217951734</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup8">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 1.5951284686548762e-06, 'y2': 0.0012970983217951734}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>1.5951284686548762e-06</value>
            <property>aerosim/mach/pow20</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow21">
      <description>pow of {'y': 6.3135824114828525}</description>
      <exp>
        <product>
          <value>6.3135824114828525</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub9">
      <description>sub of {'m': 0.9785575645200784, 'eps': 1.8292783361187905, 'h1': 0.0, 'h2': 0.0, 'xi': 6.3135824114828525}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>1.8292783361187905</value>
            <product>
              <value>0.9785575645200784</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>1.8292783361187905</value>
            <product>
              <value>0.9785575645200784</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow21</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow21</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow22">
      <description>pow of {'y': 5.999999999999999}</description>
      <exp>
        <product>
          <value>5.999999999999999</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup9">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 0.019739434218627, 'y2': 5.999999999999999}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.019739434218627</value>
            <property>aerosim/mach/pow22</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow23">
      <description>pow of {'y': 0.5000000000000001}</description>
      <exp>
        <product>
          <value>0.5000000000000001</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub10">
      <description>sub of {'m': 1.3671055529829237, 'eps': 1.143368155109957, 'h1': 0.0, 'h2': 0.0, 'xi': 0.5000000000000001}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>1.143368155109957</value>
            <product>
              <value>1.3671055529829237</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>1.143368155109957</value>
            <product>
              <value>1.3671055529829237</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow23</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow23</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow24">
      <description>pow of {'y': 5.997754007930912}</description>
      <exp>
        <product>
          <value>5.997754007930912</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup10">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 5.8460233738890125e-33, 'y2': 5.997754007930912}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>5.8460233738890125e-33</value>
            <property>aerosim/mach/pow24</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow25">
      <description>pow of {'y': 0.7912080992997088}</description>
      <exp>
        <product>
          <value>0.7912080992997088</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub11">
      <description>sub of {'m': 3.392501470643117e-11, 'eps': 6.946736681453596, 'h1': 0.0, 'h2': 0.0, 'xi': 0.7912080992997088}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>6.946736681453596</value>
            <product>
              <value>3.392501470643117e-11</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>6.946736681453596</value>
            <product>
              <value>3.392501470643117e-11</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow25</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow25</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow26">
      <description>pow of {'y': 0.17152511228136524}</description>
      <exp>
        <product>
          <value>0.17152511228136524</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup11">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 5.465679843500992e-11, 'y2': 0.17152511228136524}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>5.465679843500992e-11</value>
            <property>aerosim/mach/pow26</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow27">
      <description>pow of {'y': 5.693613493468727}</description>
      <exp>
        <product>
          <value>5.693613493468727</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub12">
      <description>sub of {'m': 1.380992740827101, 'eps': 2.7062882163430007, 'h1': 0.0, 'h2': 0.0, 'xi': 5.693613493468727}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>2.7062882163430007</value>
            <product>
              <value>1.380992740827101</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>2.7062882163430007</value>
            <product>
              <value>1.380992740827101</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow27</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow27</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/sup12">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 0.04256854943061394, 'y2': 5.999999999999999}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.04256854943061394</value>
            <property>aerosim/mach/pow22</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/e4">
      <description>e of {'h': 10.0}</description>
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
    </function>
    <function name="aerosim/mach/hsub4">
      <description>hsub of {'h': 10.0}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <property>aerosim/mach/e4</property>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsup4">
      <description>hsup of {'h': 10.0}</description>
      <product>
        <property>aerosim/mach/e4</property>
        <property>aerosim/mach/hsub4</property>
      </product>
    </function>
    <function name="aerosim/mach/pow28">
      <description>pow of {'y': 6.441579660260648}</description>
      <exp>
        <product>
          <value>6.441579660260648</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub13">
      <description>sub of {'m': 3.7744924778712075, 'eps': 0.005000000000000001, 'h1': 0.0, 'h2': 0.0, 'xi': 6.441579660260648}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>0.005000000000000001</value>
            <product>
              <value>3.7744924778712075</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>0.005000000000000001</value>
            <product>
              <value>3.7744924778712075</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow28</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow28</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow29">
      <description>pow of {'y': 5.718743256866407}</description>
      <exp>
        <product>
          <value>5.718743256866407</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup13">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 3.57010984792395, 'y2': 5.718743256866407}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>3.57010984792395</value>
            <property>aerosim/mach/pow29</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow30">
      <description>pow of {'y': 6.3347914951414905}</description>
      <exp>
        <product>
          <value>6.3347914951414905</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub14">
      <description>sub of {'m': 0.2641054397307058, 'eps': 3.5007677256629584, 'h1': 0.0, 'h2': 0.0, 'xi': 6.3347914951414905}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>3.5007677256629584</value>
            <product>
              <value>0.2641054397307058</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>3.5007677256629584</value>
            <product>
              <value>0.2641054397307058</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow30</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow30</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow31">
      <description>pow of {'y': 5.942730953901236}</description>
      <exp>
        <product>
          <value>5.942730953901236</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup14">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 3.683022635874429, 'y2': 5.942730953901236}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>3.683022635874429</value>
            <property>aerosim/mach/pow31</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/e5">
      <description>e of {'h': 14.265264565813414}</description>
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
    </function>
    <function name="aerosim/mach/hsub5">
      <description>hsub of {'h': 14.265264565813414}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <property>aerosim/mach/e5</property>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsup5">
      <description>hsup of {'h': 14.265264565813414}</description>
      <product>
        <property>aerosim/mach/e5</property>
        <property>aerosim/mach/hsub5</property>
      </product>
    </function>
    <function name="aerosim/mach/pow32">
      <description>pow of {'y': 5.532015505579735}</description>
      <exp>
        <product>
          <value>5.532015505579735</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub15">
      <description>sub of {'m': 0.12727567535109663, 'eps': 2.9868828285134557, 'h1': 0.0014578714413836032, 'h2': 0.04883343755033284, 'xi': 5.532015505579735}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>2.9868828285134557</value>
            <product>
              <value>0.12727567535109663</value>
              <sum>
                <value>1.0</value>
                <product>
                  <value>0.0014578714413836032</value>
                  <property>aerosim/mach/m2_0</property>
                </product>
                <product>
                  <value>0.04883343755033284</value>
                  <property>aerosim/mach/m3_0</property>
                </product>
              </sum>
            </product>
          </sum>
          <sum>
            <value>2.9868828285134557</value>
            <product>
              <value>0.12727567535109663</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow32</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow32</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow33">
      <description>pow of {'y': 0.15937777072158493}</description>
      <exp>
        <product>
          <value>0.15937777072158493</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/pow34">
      <description>pow of {'y': 1.2201420891321626}</description>
      <exp>
        <product>
          <value>1.2201420891321626</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup15">
      <description>sup of {'g1': -0.4612268350257285, 'y1': 0.15937777072158493, 'g2': 2.1275200883078775, 'y2': 1.2201420891321626}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>-0.4612268350257285</value>
            <property>aerosim/mach/pow33</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>2.1275200883078775</value>
            <property>aerosim/mach/pow34</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/e6">
      <description>e of {'h': 16.92882000507347}</description>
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
    </function>
    <function name="aerosim/mach/hsub6">
      <description>hsub of {'h': 16.92882000507347}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <property>aerosim/mach/e6</property>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsup6">
      <description>hsup of {'h': 16.92882000507347}</description>
      <product>
        <property>aerosim/mach/e6</property>
        <property>aerosim/mach/hsub6</property>
      </product>
    </function>
    <function name="aerosim/mach/pow35">
      <description>pow of {'y': 6.667862090926545}</description>
      <exp>
        <product>
          <value>6.667862090926545</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub16">
      <description>sub of {'m': 0.29621949070660414, 'eps': 1.243374019900366, 'h1': 2.3375770528684394, 'h2': 2.9999841544134767, 'xi': 6.667862090926545}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>1.243374019900366</value>
            <product>
              <value>0.29621949070660414</value>
              <sum>
                <value>1.0</value>
                <product>
                  <value>2.3375770528684394</value>
                  <property>aerosim/mach/m2_0</property>
                </product>
                <product>
                  <value>2.9999841544134767</value>
                  <property>aerosim/mach/m3_0</property>
                </product>
              </sum>
            </product>
          </sum>
          <sum>
            <value>1.243374019900366</value>
            <product>
              <value>0.29621949070660414</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow35</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow35</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow36">
      <description>pow of {'y': 3.557085460688586}</description>
      <exp>
        <product>
          <value>3.557085460688586</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/pow37">
      <description>pow of {'y': 3.4893553932930343}</description>
      <exp>
        <product>
          <value>3.4893553932930343</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup16">
      <description>sup of {'g1': 0.6656784298735422, 'y1': 3.557085460688586, 'g2': 3.054414527078765, 'y2': 3.4893553932930343}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.6656784298735422</value>
            <property>aerosim/mach/pow36</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>3.054414527078765</value>
            <property>aerosim/mach/pow37</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/e7">
      <description>e of {'h': 10.782030566609338}</description>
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
    </function>
    <function name="aerosim/mach/hsub7">
      <description>hsub of {'h': 10.782030566609338}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <property>aerosim/mach/e7</property>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsup7">
      <description>hsup of {'h': 10.782030566609338}</description>
      <product>
        <property>aerosim/mach/e7</property>
        <property>aerosim/mach/hsub7</property>
      </product>
    </function>
    <function name="aerosim/mach/pow38">
      <description>pow of {'y': 11.999999999947024}</description>
      <exp>
        <product>
          <value>11.999999999947024</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub17">
      <description>sub of {'m': 4.55202006080403, 'eps': 0.07847032127781585, 'h1': 2.312571840695249e-06, 'h2': 1.3007782682698258e-06, 'xi': 11.999999999947024}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>0.07847032127781585</value>
            <product>
              <value>4.55202006080403</value>
              <sum>
                <value>1.0</value>
                <product>
                  <value>2.312571840695249e-06</value>
                  <property>aerosim/mach/m2_0</property>
                </product>
                <product>
                  <value>1.3007782682698258e-06</value>
                  <property>aerosim/mach/m3_0</property>
                </product>
              </sum>
            </product>
          </sum>
          <sum>
            <value>0.07847032127781585</value>
            <product>
              <value>4.55202006080403</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow38</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow38</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow39">
      <description>pow of {'y': 0.8430033848743566}</description>
      <exp>
        <product>
          <value>0.8430033848743566</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/pow40">
      <description>pow of {'y': 5.999999992215148}</description>
      <exp>
        <product>
          <value>5.999999992215148</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup17">
      <description>sup of {'g1': -0.9351771064722305, 'y1': 0.8430033848743566, 'g2': 2.771610012277791, 'y2': 5.999999992215148}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>-0.9351771064722305</value>
            <property>aerosim/mach/pow39</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>2.771610012277791</value>
            <property>aerosim/mach/pow40</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow41">
      <description>pow of {'y': 0.500022666241222}</description>
      <exp>
        <product>
          <value>0.500022666241222</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub18">
      <description>sub of {'m': 7.08445136699644e-29, 'eps': 9.260715588439043, 'h1': 0.0, 'h2': 0.0, 'xi': 0.500022666241222}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>9.260715588439043</value>
            <product>
              <value>7.08445136699644e-29</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>9.260715588439043</value>
            <product>
              <value>7.08445136699644e-29</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow41</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow41</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/sup18">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 0.06169722427541477, 'y2': 5.999999999999999}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.06169722427541477</value>
            <property>aerosim/mach/pow22</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/sup19">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 0.55, 'y2': 2.0}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.55</value>
            <property>aerosim/mach/m2_0</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow42">
      <description>pow of {'y': 5.819263431704208}</description>
      <exp>
        <product>
          <value>5.819263431704208</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub19">
      <description>sub of {'m': 1.071932743191052, 'eps': 2.0843822506773426, 'h1': 0.0, 'h2': 0.0, 'xi': 5.819263431704208}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>2.0843822506773426</value>
            <product>
              <value>1.071932743191052</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>2.0843822506773426</value>
            <product>
              <value>1.071932743191052</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow42</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow42</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow43">
      <description>pow of {'y': 5.999999999654714}</description>
      <exp>
        <product>
          <value>5.999999999654714</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup20">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 0.04214991835457349, 'y2': 5.999999999654714}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.04214991835457349</value>
            <property>aerosim/mach/pow43</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow44">
      <description>pow of {'y': 5.997024170047017}</description>
      <exp>
        <product>
          <value>5.997024170047017</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub20">
      <description>sub of {'m': 1.2732322559928915, 'eps': 2.9786457434786544, 'h1': 0.0, 'h2': 0.0, 'xi': 5.997024170047017}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>2.9786457434786544</value>
            <product>
              <value>1.2732322559928915</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>2.9786457434786544</value>
            <product>
              <value>1.2732322559928915</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow44</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow44</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow45">
      <description>pow of {'y': 1.2623857312357158}</description>
      <exp>
        <product>
          <value>1.2623857312357158</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup21">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 1.5036241066724896, 'y2': 1.2623857312357158}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>1.5036241066724896</value>
            <property>aerosim/mach/pow45</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow46">
      <description>pow of {'y': 11.999885238086101}</description>
      <exp>
        <product>
          <value>11.999885238086101</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub21">
      <description>sub of {'m': 0.26908941743434234, 'eps': 6.2044875906844785, 'h1': 0.0, 'h2': 0.0, 'xi': 11.999885238086101}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>6.2044875906844785</value>
            <product>
              <value>0.26908941743434234</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>6.2044875906844785</value>
            <product>
              <value>0.26908941743434234</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow46</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow46</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow47">
      <description>pow of {'y': 5.3724777581073955}</description>
      <exp>
        <product>
          <value>5.3724777581073955</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup22">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 2.9920715964714186, 'y2': 5.3724777581073955}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>2.9920715964714186</value>
            <property>aerosim/mach/pow47</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow48">
      <description>pow of {'y': 0.5023280165418191}</description>
      <exp>
        <product>
          <value>0.5023280165418191</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub22">
      <description>sub of {'m': 1.2749679738264535e-13, 'eps': 9.988322294389796, 'h1': 0.0, 'h2': 0.0, 'xi': 0.5023280165418191}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>9.988322294389796</value>
            <product>
              <value>1.2749679738264535e-13</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>9.988322294389796</value>
            <product>
              <value>1.2749679738264535e-13</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow48</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow48</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow49">
      <description>pow of {'y': 0.0011686338460777602}</description>
      <exp>
        <product>
          <value>0.0011686338460777602</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup23">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 1.8217721878572603e-23, 'y2': 0.0011686338460777602}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>1.8217721878572603e-23</value>
            <property>aerosim/mach/pow49</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow50">
      <description>pow of {'y': 6.324420833161967}</description>
      <exp>
        <product>
          <value>6.324420833161967</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub23">
      <description>sub of {'m': 1.0008948583046766, 'eps': 1.8741557102686197, 'h1': 0.0, 'h2': 0.0, 'xi': 6.324420833161967}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>1.8741557102686197</value>
            <product>
              <value>1.0008948583046766</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>1.8741557102686197</value>
            <product>
              <value>1.0008948583046766</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow50</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow50</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/sup24">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 0.019746500614526468, 'y2': 5.999999999999999}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.019746500614526468</value>
            <property>aerosim/mach/pow22</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/sub24">
      <description>sub of {'m': 0.897862182277834, 'eps': 2.3254690739602903, 'h1': 0.0, 'h2': 0.0, 'xi': 0.5000000000000001}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>2.3254690739602903</value>
            <product>
              <value>0.897862182277834</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>2.3254690739602903</value>
            <product>
              <value>0.897862182277834</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow23</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow23</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow51">
      <description>pow of {'y': 5.923094289356147}</description>
      <exp>
        <product>
          <value>5.923094289356147</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup25">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 3.127718194845435e-34, 'y2': 5.923094289356147}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>3.127718194845435e-34</value>
            <property>aerosim/mach/pow51</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow52">
      <description>pow of {'y': 5.849576928810436}</description>
      <exp>
        <product>
          <value>5.849576928810436</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub25">
      <description>sub of {'m': 1.4446033685804747, 'eps': 2.7282978529570894, 'h1': 0.0, 'h2': 0.0, 'xi': 5.849576928810436}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>2.7282978529570894</value>
            <product>
              <value>1.4446033685804747</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>2.7282978529570894</value>
            <product>
              <value>1.4446033685804747</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow52</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow52</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/sup26">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 0.047863342653496226, 'y2': 5.999999999999999}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.047863342653496226</value>
            <property>aerosim/mach/pow22</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow53">
      <description>pow of {'y': 5.829575799722297}</description>
      <exp>
        <product>
          <value>5.829575799722297</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub26">
      <description>sub of {'m': 0.7200034639516458, 'eps': 1.5750756446338916, 'h1': 0.0, 'h2': 0.0, 'xi': 5.829575799722297}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>1.5750756446338916</value>
            <product>
              <value>0.7200034639516458</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>1.5750756446338916</value>
            <product>
              <value>0.7200034639516458</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow53</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow53</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow54">
      <description>pow of {'y': 0.9222448914439249}</description>
      <exp>
        <product>
          <value>0.9222448914439249</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup27">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 1.9477676313948575, 'y2': 0.9222448914439249}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>1.9477676313948575</value>
            <property>aerosim/mach/pow54</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow55">
      <description>pow of {'y': 11.999999999999998}</description>
      <exp>
        <product>
          <value>11.999999999999998</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub27">
      <description>sub of {'m': 0.36325733135933513, 'eps': 7.7906062163949015, 'h1': 0.0, 'h2': 0.0, 'xi': 11.999999999999998}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>7.7906062163949015</value>
            <product>
              <value>0.36325733135933513</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>7.7906062163949015</value>
            <product>
              <value>0.36325733135933513</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow55</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow55</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow56">
      <description>pow of {'y': 2.2758332106089587}</description>
      <exp>
        <product>
          <value>2.2758332106089587</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup28">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 3.4851056083221446, 'y2': 2.2758332106089587}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>3.4851056083221446</value>
            <property>aerosim/mach/pow56</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow57">
      <description>pow of {'y': 1.6970910964144656}</description>
      <exp>
        <product>
          <value>1.6970910964144656</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub28">
      <description>sub of {'m': 0.00037546604876748444, 'eps': 5.514028793094845, 'h1': 0.0, 'h2': 0.0, 'xi': 1.6970910964144656}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>5.514028793094845</value>
            <product>
              <value>0.00037546604876748444</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>5.514028793094845</value>
            <product>
              <value>0.00037546604876748444</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow57</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow57</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow58">
      <description>pow of {'y': 0.0021320749147730506}</description>
      <exp>
        <product>
          <value>0.0021320749147730506</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup29">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 0.00058261988592421, 'y2': 0.0021320749147730506}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.00058261988592421</value>
            <property>aerosim/mach/pow58</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/e8">
      <description>e of {'h': 14.437341965262847}</description>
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
    </function>
    <function name="aerosim/mach/hsub8">
      <description>hsub of {'h': 14.437341965262847}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <property>aerosim/mach/e8</property>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsup8">
      <description>hsup of {'h': 14.437341965262847}</description>
      <product>
        <property>aerosim/mach/e8</property>
        <property>aerosim/mach/hsub8</property>
      </product>
    </function>
    <function name="aerosim/mach/pow59">
      <description>pow of {'y': 0.5045315158716156}</description>
      <exp>
        <product>
          <value>0.5045315158716156</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub29">
      <description>sub of {'m': 0.0002547986252337225, 'eps': 3.838949517660713, 'h1': 0.09222894163737425, 'h2': 0.11347496795150487, 'xi': 0.5045315158716156}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>3.838949517660713</value>
            <product>
              <value>0.0002547986252337225</value>
              <sum>
                <value>1.0</value>
                <product>
                  <value>0.09222894163737425</value>
                  <property>aerosim/mach/m2_0</property>
                </product>
                <product>
                  <value>0.11347496795150487</value>
                  <property>aerosim/mach/m3_0</property>
                </product>
              </sum>
            </product>
          </sum>
          <sum>
            <value>3.838949517660713</value>
            <product>
              <value>0.0002547986252337225</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow59</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow59</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow60">
      <description>pow of {'y': 0.46333300488457}</description>
      <exp>
        <product>
          <value>0.46333300488457</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/pow61">
      <description>pow of {'y': 0.00014329175558536758}</description>
      <exp>
        <product>
          <value>0.00014329175558536758</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup30">
      <description>sup of {'g1': 1.1239120243255312, 'y1': 0.46333300488457, 'g2': 1.2658221243140593, 'y2': 0.00014329175558536758}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>1.1239120243255312</value>
            <property>aerosim/mach/pow60</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>1.2658221243140593</value>
            <property>aerosim/mach/pow61</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/e9">
      <description>e of {'h': 6.844368631100646}</description>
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
    </function>
    <function name="aerosim/mach/hsub9">
      <description>hsub of {'h': 6.844368631100646}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <property>aerosim/mach/e9</property>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsup9">
      <description>hsup of {'h': 6.844368631100646}</description>
      <product>
        <property>aerosim/mach/e9</property>
        <property>aerosim/mach/hsub9</property>
      </product>
    </function>
    <function name="aerosim/mach/pow62">
      <description>pow of {'y': 2.7513945739120684}</description>
      <exp>
        <product>
          <value>2.7513945739120684</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub30">
      <description>sub of {'m': 0.5153249827470325, 'eps': 0.5187731009191181, 'h1': 0.0030994592761050504, 'h2': 0.14750837644072137, 'xi': 2.7513945739120684}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>0.5187731009191181</value>
            <product>
              <value>0.5153249827470325</value>
              <sum>
                <value>1.0</value>
                <product>
                  <value>0.0030994592761050504</value>
                  <property>aerosim/mach/m2_0</property>
                </product>
                <product>
                  <value>0.14750837644072137</value>
                  <property>aerosim/mach/m3_0</property>
                </product>
              </sum>
            </product>
          </sum>
          <sum>
            <value>0.5187731009191181</value>
            <product>
              <value>0.5153249827470325</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow62</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow62</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow63">
      <description>pow of {'y': 0.0004411127993229144}</description>
      <exp>
        <product>
          <value>0.0004411127993229144</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/pow64">
      <description>pow of {'y': 2.0352290287710986}</description>
      <exp>
        <product>
          <value>2.0352290287710986</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup31">
      <description>sup of {'g1': 0.6711085288608043, 'y1': 0.0004411127993229144, 'g2': 0.37336201842039707, 'y2': 2.0352290287710986}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.6711085288608043</value>
            <property>aerosim/mach/pow63</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.37336201842039707</value>
            <property>aerosim/mach/pow64</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/e10">
      <description>e of {'h': 5.125810386905437}</description>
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
    </function>
    <function name="aerosim/mach/hsub10">
      <description>hsub of {'h': 5.125810386905437}</description>
      <quotient>
        <value>1.0</value>
        <sum>
          <value>1.0</value>
          <property>aerosim/mach/e10</property>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/hsup10">
      <description>hsup of {'h': 5.125810386905437}</description>
      <product>
        <property>aerosim/mach/e10</property>
        <property>aerosim/mach/hsub10</property>
      </product>
    </function>
    <function name="aerosim/mach/pow65">
      <description>pow of {'y': 11.99999999922407}</description>
      <exp>
        <product>
          <value>11.99999999922407</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub31">
      <description>sub of {'m': 2.4871415085188255, 'eps': 0.5609319690836113, 'h1': 8.400824645371301e-08, 'h2': 5.646214042531517e-09, 'xi': 11.99999999922407}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>0.5609319690836113</value>
            <product>
              <value>2.4871415085188255</value>
              <sum>
                <value>1.0</value>
                <product>
                  <value>8.400824645371301e-08</value>
                  <property>aerosim/mach/m2_0</property>
                </product>
                <product>
                  <value>5.646214042531517e-09</value>
                  <property>aerosim/mach/m3_0</property>
                </product>
              </sum>
            </product>
          </sum>
          <sum>
            <value>0.5609319690836113</value>
            <product>
              <value>2.4871415085188255</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow65</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow65</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow66">
      <description>pow of {'y': 2.4337826868219485}</description>
      <exp>
        <product>
          <value>2.4337826868219485</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/pow67">
      <description>pow of {'y': 0.023742192287553303}</description>
      <exp>
        <product>
          <value>0.023742192287553303</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup32">
      <description>sup of {'g1': 4.999307077896278, 'y1': 2.4337826868219485, 'g2': 0.8944191084070076, 'y2': 0.023742192287553303}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>4.999307077896278</value>
            <property>aerosim/mach/pow66</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.8944191084070076</value>
            <property>aerosim/mach/pow67</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow68">
      <description>pow of {'y': 0.5008731799630638}</description>
      <exp>
        <product>
          <value>0.5008731799630638</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub32">
      <description>sub of {'m': 7.675586517226764e-14, 'eps': 9.765446284641701, 'h1': 0.0, 'h2': 0.0, 'xi': 0.5008731799630638}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>9.765446284641701</value>
            <product>
              <value>7.675586517226764e-14</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>9.765446284641701</value>
            <product>
              <value>7.675586517226764e-14</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow68</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow68</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow69">
      <description>pow of {'y': 0.009633670932186698}</description>
      <exp>
        <product>
          <value>0.009633670932186698</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup33">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 4.047345938961456e-10, 'y2': 0.009633670932186698}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>4.047345938961456e-10</value>
            <property>aerosim/mach/pow69</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow70">
      <description>pow of {'y': 5.813828885836524}</description>
      <exp>
        <product>
          <value>5.813828885836524</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub33">
      <description>sub of {'m': 1.180714292918197, 'eps': 2.281266668799387, 'h1': 0.0, 'h2': 0.0, 'xi': 5.813828885836524}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>2.281266668799387</value>
            <product>
              <value>1.180714292918197</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>2.281266668799387</value>
            <product>
              <value>1.180714292918197</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow70</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow70</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow71">
      <description>pow of {'y': 5.999999999855036}</description>
      <exp>
        <product>
          <value>5.999999999855036</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup34">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 0.04218533109371782, 'y2': 5.999999999855036}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.04218533109371782</value>
            <property>aerosim/mach/pow71</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow72">
      <description>pow of {'y': 7.567149314051423}</description>
      <exp>
        <product>
          <value>7.567149314051423</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub34">
      <description>sub of {'m': 0.565984707920455, 'eps': 3.5711027653199228, 'h1': 0.0, 'h2': 0.0, 'xi': 7.567149314051423}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>3.5711027653199228</value>
            <product>
              <value>0.565984707920455</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>3.5711027653199228</value>
            <product>
              <value>0.565984707920455</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow72</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow72</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow73">
      <description>pow of {'y': 0.5087702788674051}</description>
      <exp>
        <product>
          <value>0.5087702788674051</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup35">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 0.5223580514579066, 'y2': 0.5087702788674051}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.5223580514579066</value>
            <property>aerosim/mach/pow73</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow74">
      <description>pow of {'y': 0.5000873647540204}</description>
      <exp>
        <product>
          <value>0.5000873647540204</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub35">
      <description>sub of {'m': 7.416405573713025e-10, 'eps': 4.589161710635558, 'h1': 0.0, 'h2': 0.0, 'xi': 0.5000873647540204}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>4.589161710635558</value>
            <product>
              <value>7.416405573713025e-10</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>4.589161710635558</value>
            <product>
              <value>7.416405573713025e-10</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow74</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow74</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow75">
      <description>pow of {'y': 5.765220074535413}</description>
      <exp>
        <product>
          <value>5.765220074535413</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup36">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 3.7201666361457284, 'y2': 5.765220074535413}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>3.7201666361457284</value>
            <property>aerosim/mach/pow75</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow76">
      <description>pow of {'y': 0.5000007712191329}</description>
      <exp>
        <product>
          <value>0.5000007712191329</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub36">
      <description>sub of {'m': 0.010667545569023437, 'eps': 6.410041432267676, 'h1': 0.0, 'h2': 0.0, 'xi': 0.5000007712191329}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>6.410041432267676</value>
            <product>
              <value>0.010667545569023437</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>6.410041432267676</value>
            <product>
              <value>0.010667545569023437</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow76</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow76</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow77">
      <description>pow of {'y': 0.06998660543228381}</description>
      <exp>
        <product>
          <value>0.06998660543228381</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup37">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 0.00031273937440316833, 'y2': 0.06998660543228381}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.00031273937440316833</value>
            <property>aerosim/mach/pow77</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow78">
      <description>pow of {'y': 6.224816590754622}</description>
      <exp>
        <product>
          <value>6.224816590754622</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub37">
      <description>sub of {'m': 1.039658166060975, 'eps': 1.912604507385516, 'h1': 0.0, 'h2': 0.0, 'xi': 6.224816590754622}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>1.912604507385516</value>
            <product>
              <value>1.039658166060975</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>1.912604507385516</value>
            <product>
              <value>1.039658166060975</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow78</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow78</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/sup38">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 0.02102711465397334, 'y2': 5.999999999999999}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.02102711465397334</value>
            <property>aerosim/mach/pow22</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow79">
      <description>pow of {'y': 0.5000019196783372}</description>
      <exp>
        <product>
          <value>0.5000019196783372</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub38">
      <description>sub of {'m': 6.240090144455065e-34, 'eps': 4.530819211480338, 'h1': 0.0, 'h2': 0.0, 'xi': 0.5000019196783372}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>4.530819211480338</value>
            <product>
              <value>6.240090144455065e-34</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>4.530819211480338</value>
            <product>
              <value>6.240090144455065e-34</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow79</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow79</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow80">
      <description>pow of {'y': 0.12752417910729708}</description>
      <exp>
        <product>
          <value>0.12752417910729708</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup39">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 2.853880604109355, 'y2': 0.12752417910729708}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>2.853880604109355</value>
            <property>aerosim/mach/pow80</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow81">
      <description>pow of {'y': 0.5000291982524931}</description>
      <exp>
        <product>
          <value>0.5000291982524931</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub39">
      <description>sub of {'m': 0.003906087772819504, 'eps': 6.700984994251779, 'h1': 0.0, 'h2': 0.0, 'xi': 0.5000291982524931}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>6.700984994251779</value>
            <product>
              <value>0.003906087772819504</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>6.700984994251779</value>
            <product>
              <value>0.003906087772819504</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow81</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow81</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow82">
      <description>pow of {'y': 0.25511001793694615}</description>
      <exp>
        <product>
          <value>0.25511001793694615</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup40">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 0.0001627480926181649, 'y2': 0.25511001793694615}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0001627480926181649</value>
            <property>aerosim/mach/pow82</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow83">
      <description>pow of {'y': 5.831451198832161}</description>
      <exp>
        <product>
          <value>5.831451198832161</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub40">
      <description>sub of {'m': 1.3890827074763559, 'eps': 2.6517527540186827, 'h1': 0.0, 'h2': 0.0, 'xi': 5.831451198832161}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>2.6517527540186827</value>
            <product>
              <value>1.3890827074763559</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>2.6517527540186827</value>
            <product>
              <value>1.3890827074763559</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow83</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow83</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/sup41">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 0.04698054108853307, 'y2': 5.999999999999999}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.04698054108853307</value>
            <property>aerosim/mach/pow22</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/pow84">
      <description>pow of {'y': 3.4819623068073047}</description>
      <exp>
        <product>
          <value>3.4819623068073047</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sub41">
      <description>sub of {'m': 1.4565871869472533, 'eps': 0.26191245318799034, 'h1': 0.0, 'h2': 0.0, 'xi': 3.4819623068073047}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>0.26191245318799034</value>
            <product>
              <value>1.4565871869472533</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>0.26191245318799034</value>
            <product>
              <value>1.4565871869472533</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow84</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow84</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow85">
      <description>pow of {'y': 0.00324871226626014}</description>
      <exp>
        <product>
          <value>0.00324871226626014</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup42">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 0.0067196308915777395, 'y2': 0.00324871226626014}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0067196308915777395</value>
            <property>aerosim/mach/pow85</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/mach/sub42">
      <description>sub of {'m': 0.39875795816543635, 'eps': 9.382770061348385, 'h1': 0.0, 'h2': 0.0, 'xi': 11.999999999999998}</description>
      <sqrt>
        <quotient>
          <sum>
            <value>9.382770061348385</value>
            <product>
              <value>0.39875795816543635</value>
              <value>1.0</value>
            </product>
          </sum>
          <sum>
            <value>9.382770061348385</value>
            <product>
              <value>0.39875795816543635</value>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow55</property>
              </difference>
              <difference>
                <value>1.0</value>
                <property>aerosim/mach/pow55</property>
              </difference>
            </product>
          </sum>
        </quotient>
      </sqrt>
    </function>
    <function name="aerosim/mach/pow86">
      <description>pow of {'y': 1.982397754651307}</description>
      <exp>
        <product>
          <value>1.982397754651307</value>
          <property>aerosim/mach/lnmach0</property>
        </product>
      </exp>
    </function>
    <function name="aerosim/mach/sup43">
      <description>sup of {'g1': 0.0, 'y1': 1.0, 'g2': 3.5448302960809994, 'y2': 1.982397754651307}</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <product>
            <value>0.0</value>
            <property>velocities/mach</property>
          </product>
        </sum>
        <sum>
          <value>1.0</value>
          <product>
            <value>3.5448302960809994</value>
            <property>aerosim/mach/pow86</property>
          </product>
        </sum>
      </quotient>
    </function>
    <function name="aerosim/coeff/CD">
      <description>CD, Eq. 31</description>
      <sum>
        <product>
          <value>0.060233293586876</value>
          <property>aerosim/mach/hsub0</property>
          <property>aerosim/mach/sub0</property>
          <property>aerosim/basis/uu</property>
        </product>
        <product>
          <value>-4.5478733058751315</value>
          <property>aerosim/mach/hsup0</property>
          <property>aerosim/mach/sup0</property>
          <property>aerosim/basis/uu</property>
        </product>
        <product>
          <value>0.014051696913319185</value>
          <property>aerosim/mach/hsub1</property>
          <property>aerosim/mach/sub1</property>
          <property>aerosim/basis/uw</property>
        </product>
        <product>
          <value>0.37468474150448583</value>
          <property>aerosim/mach/hsup1</property>
          <property>aerosim/mach/sup1</property>
          <property>aerosim/basis/uw</property>
        </product>
        <product>
          <value>4.242861980846775</value>
          <property>aerosim/mach/hsub2</property>
          <property>aerosim/mach/sub2</property>
          <property>aerosim/basis/ww</property>
        </product>
        <product>
          <value>11.893444223955148</value>
          <property>aerosim/mach/hsup2</property>
          <property>aerosim/mach/sup2</property>
          <property>aerosim/basis/ww</property>
        </product>
        <product>
          <value>0.6375572140820952</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub3</property>
          <property>aerosim/basis/vv</property>
        </product>
        <product>
          <value>2.0030086790118955</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup3</property>
          <property>aerosim/basis/vv</property>
        </product>
        <product>
          <value>0.0018642350478813728</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub4</property>
          <property>aerosim/controls/de-rad</property>
        </product>
        <product>
          <value>0.001864235077927555</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup4</property>
          <property>aerosim/controls/de-rad</property>
        </product>
        <product>
          <value>5.441087477512363e-12</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub5</property>
          <property>aerosim/basis/de_alpha</property>
        </product>
        <product>
          <value>-1.0800084744808354e-11</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup5</property>
          <property>aerosim/basis/de_alpha</property>
        </product>
        <product>
          <value>0.45198253950985434</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub6</property>
          <property>aerosim/controls/de-rad</property>
          <property>aerosim/controls/de-rad</property>
        </product>
        <product>
          <value>0.45198253997155213</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup6</property>
          <property>aerosim/controls/de-rad</property>
          <property>aerosim/controls/de-rad</property>
        </product>
        <product>
          <value>0.26999999987230827</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub7</property>
          <property>aerosim/basis/da2</property>
        </product>
        <product>
          <value>0.2700000002293176</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup7</property>
          <property>aerosim/basis/da2</property>
        </product>
        <product>
          <value>0.18999762021816655</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub8</property>
          <property>aerosim/controls/dr-rad</property>
          <property>aerosim/controls/dr-rad</property>
        </product>
        <product>
          <value>0.19000003178823976</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup8</property>
          <property>aerosim/controls/dr-rad</property>
          <property>aerosim/controls/dr-rad</property>
        </product>
      </sum>
    </function>
    <function name="aerosim/coeff/CS">
      <description>CS, Eq. 31</description>
      <sum>
        <product>
          <value>0.8571010058761956</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub9</property>
          <property>aerosim/basis/uv</property>
        </product>
        <product>
          <value>0.418037215427222</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup9</property>
          <property>aerosim/basis/uv</property>
        </product>
        <product>
          <value>0.19626415959996102</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub10</property>
          <property>aerosim/basis/vw</property>
        </product>
        <product>
          <value>0.2776890393181376</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup10</property>
          <property>aerosim/basis/vw</property>
        </product>
        <product>
          <value>0.050028887903465505</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/basis/up</property>
        </product>
        <product>
          <value>0.050028887903465505</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/basis/up</property>
        </product>
        <product>
          <value>-0.4699999999893249</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/basis/ur</property>
        </product>
        <product>
          <value>-0.46999999998932496</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/basis/ur</property>
        </product>
        <product>
          <value>0.09525824796630485</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/basis/wp</property>
        </product>
        <product>
          <value>0.0952582479663048</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/basis/wp</property>
        </product>
        <product>
          <value>0.018000000002267206</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub11</property>
          <property>aerosim/controls/da-rad</property>
        </product>
        <product>
          <value>0.01800000000329641</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup11</property>
          <property>aerosim/controls/da-rad</property>
        </product>
        <product>
          <value>-0.26697531901354155</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub12</property>
          <property>aerosim/controls/dr-rad</property>
        </product>
        <product>
          <value>-0.19993983286178812</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup12</property>
          <property>aerosim/controls/dr-rad</property>
        </product>
        <product>
          <value>-0.0016190621151407887</value>
          <property>aerosim/mach/hsub4</property>
          <property>aerosim/mach/sub13</property>
          <property>aerosim/basis/dr_alpha</property>
        </product>
        <product>
          <value>0.04109034959144919</value>
          <property>aerosim/mach/hsup4</property>
          <property>aerosim/mach/sup13</property>
          <property>aerosim/basis/dr_alpha</property>
        </product>
        <product>
          <value>0.013937371598119816</value>
          <property>aerosim/mach/hsub4</property>
          <property>aerosim/mach/sub14</property>
          <property>aerosim/basis/dr_absdr</property>
        </product>
        <product>
          <value>0.13272900966314816</value>
          <property>aerosim/mach/hsup4</property>
          <property>aerosim/mach/sup14</property>
          <property>aerosim/basis/dr_absdr</property>
        </product>
      </sum>
    </function>
    <function name="aerosim/coeff/CL">
      <description>CL, Eq. 31</description>
      <sum>
        <product>
          <value>0.039995482298831944</value>
          <property>aerosim/mach/hsub5</property>
          <property>aerosim/mach/sub15</property>
          <property>aerosim/basis/uu</property>
        </product>
        <product>
          <value>-1.0194554232608142</value>
          <property>aerosim/mach/hsup5</property>
          <property>aerosim/mach/sup15</property>
          <property>aerosim/basis/uu</property>
        </product>
        <product>
          <value>4.569485238438813</value>
          <property>aerosim/mach/hsub6</property>
          <property>aerosim/mach/sub16</property>
          <property>aerosim/basis/uw</property>
        </product>
        <product>
          <value>12.82774030239449</value>
          <property>aerosim/mach/hsup6</property>
          <property>aerosim/mach/sup16</property>
          <property>aerosim/basis/uw</property>
        </product>
        <product>
          <value>0.30787829492984237</value>
          <property>aerosim/mach/hsub7</property>
          <property>aerosim/mach/sub17</property>
          <property>aerosim/basis/ww</property>
        </product>
        <product>
          <value>-30.548793312565206</value>
          <property>aerosim/mach/hsup7</property>
          <property>aerosim/mach/sup17</property>
          <property>aerosim/basis/ww</property>
        </product>
        <product>
          <value>-0.032727781955924365</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub18</property>
          <property>aerosim/basis/vv</property>
        </product>
        <product>
          <value>-0.2882950312893844</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup18</property>
          <property>aerosim/basis/vv</property>
        </product>
        <product>
          <value>2.4093912490828493</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/basis/uq</property>
        </product>
        <product>
          <value>2.552087258039693</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup19</property>
          <property>aerosim/basis/uq</property>
        </product>
        <product>
          <value>0.24193271411889633</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/basis/wq</property>
        </product>
        <product>
          <value>0.22570213786439125</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/basis/wq</property>
        </product>
        <product>
          <value>1.6141605000837722</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub19</property>
          <property>aerosim/controls/de-rad</property>
        </product>
        <product>
          <value>1.1954142569667903</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup20</property>
          <property>aerosim/controls/de-rad</property>
        </product>
        <product>
          <value>-0.5143753073924994</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub20</property>
          <property>aerosim/basis/de_alpha</property>
        </product>
        <product>
          <value>-0.9645568395115215</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup21</property>
          <property>aerosim/basis/de_alpha</property>
        </product>
        <product>
          <value>-0.4193190516184899</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub21</property>
          <property>aerosim/basis/de3</property>
        </product>
        <product>
          <value>-2.0189704418615593</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup22</property>
          <property>aerosim/basis/de3</property>
        </product>
        <product>
          <value>1.0</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/basis/A2</property>
        </product>
        <product>
          <value>0.6</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/basis/A2</property>
        </product>
        <product>
          <value>-0.18000000007109965</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub22</property>
          <property>aerosim/basis/da2</property>
        </product>
        <product>
          <value>-0.18000000001098487</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup23</property>
          <property>aerosim/basis/da2</property>
        </product>
      </sum>
    </function>
    <function name="aerosim/coeff/Cl">
      <description>Cl, Eq. 31</description>
      <sum>
        <product>
          <value>-0.042036444455661647</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub23</property>
          <property>aerosim/basis/uv</property>
        </product>
        <product>
          <value>-0.020513042826207358</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup24</property>
          <property>aerosim/basis/uv</property>
        </product>
        <product>
          <value>-0.03777866914539001</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub24</property>
          <property>aerosim/basis/vw</property>
        </product>
        <product>
          <value>-0.043784203937300085</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup25</property>
          <property>aerosim/basis/vw</property>
        </product>
        <product>
          <value>-0.029466481950133086</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/basis/up</property>
        </product>
        <product>
          <value>-0.018174418722797132</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/basis/up</property>
        </product>
        <product>
          <value>0.00950548870130697</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/basis/ur</property>
        </product>
        <product>
          <value>0.00950548870130697</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/basis/ur</property>
        </product>
        <product>
          <value>-0.003400687734439477</value>
          <property>aerosim/mach/hsub4</property>
          <property>aerosim/basis/wp</property>
        </product>
        <product>
          <value>-0.0014444063526841357</value>
          <property>aerosim/mach/hsup4</property>
          <property>aerosim/basis/wp</property>
        </product>
        <product>
          <value>0.019999067118776696</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/basis/wr</property>
        </product>
        <product>
          <value>0.01999906711877667</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/basis/wr</property>
        </product>
        <product>
          <value>-0.053242102192615576</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub25</property>
          <property>aerosim/controls/da-rad</property>
        </product>
        <product>
          <value>-0.03999058097722108</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup26</property>
          <property>aerosim/controls/da-rad</property>
        </product>
        <product>
          <value>0.04251718205993035</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub26</property>
          <property>aerosim/controls/da-rad</property>
          <property>aero/alpha-rad</property>
        </product>
        <product>
          <value>0.09167240460515746</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup27</property>
          <property>aerosim/controls/da-rad</property>
          <property>aero/alpha-rad</property>
        </product>
        <product>
          <value>0.018955131652561904</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub27</property>
          <property>aerosim/controls/da-rad</property>
          <abs>
            <property>aerosim/controls/da-rad</property>
          </abs>
        </product>
        <product>
          <value>0.111021291191161</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup28</property>
          <property>aerosim/controls/da-rad</property>
          <abs>
            <property>aerosim/controls/da-rad</property>
          </abs>
        </product>
        <product>
          <value>0.0027999799851641206</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub28</property>
          <property>aerosim/controls/dr-rad</property>
        </product>
        <product>
          <value>0.002801601292588224</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup29</property>
          <property>aerosim/controls/dr-rad</property>
        </product>
      </sum>
    </function>
    <function name="aerosim/coeff/Cm">
      <description>Cm, Eq. 31</description>
      <sum>
        <product>
          <value>-0.019973766783818146</value>
          <property>aerosim/mach/hsub8</property>
          <property>aerosim/mach/sub29</property>
          <property>aerosim/basis/uu</property>
        </product>
        <product>
          <value>-0.05787737438352797</value>
          <property>aerosim/mach/hsup8</property>
          <property>aerosim/mach/sup30</property>
          <property>aerosim/basis/uu</property>
        </product>
        <product>
          <value>0.05034197427597861</value>
          <property>aerosim/mach/hsub9</property>
          <property>aerosim/mach/sub30</property>
          <property>aerosim/basis/uw</property>
        </product>
        <product>
          <value>-0.19585340399247902</value>
          <property>aerosim/mach/hsup9</property>
          <property>aerosim/mach/sup31</property>
          <property>aerosim/basis/uw</property>
        </product>
        <product>
          <value>-0.08428827004311654</value>
          <property>aerosim/mach/hsub10</property>
          <property>aerosim/mach/sub31</property>
          <property>aerosim/basis/ww</property>
        </product>
        <product>
          <value>-0.023437549839637226</value>
          <property>aerosim/mach/hsup10</property>
          <property>aerosim/mach/sup32</property>
          <property>aerosim/basis/ww</property>
        </product>
        <product>
          <value>-0.015695631446878078</value>
          <property>aerosim/mach/hsub4</property>
          <property>aerosim/mach/sub32</property>
          <property>aerosim/basis/vv</property>
        </product>
        <product>
          <value>-0.07882712155944493</value>
          <property>aerosim/mach/hsup4</property>
          <property>aerosim/mach/sup33</property>
          <property>aerosim/basis/vv</property>
        </product>
        <product>
          <value>-3.915260779820967</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/basis/uq</property>
        </product>
        <product>
          <value>-4.147141795056562</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup19</property>
          <property>aerosim/basis/uq</property>
        </product>
        <product>
          <value>-0.393140656391917</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/basis/wq</property>
        </product>
        <product>
          <value>-0.36676598169146446</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/basis/wq</property>
        </product>
        <product>
          <value>-1.283895976620147</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub33</property>
          <property>aerosim/controls/de-rad</property>
        </product>
        <product>
          <value>-0.950893203447109</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup34</property>
          <property>aerosim/controls/de-rad</property>
        </product>
        <product>
          <value>0.4104085627967735</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub34</property>
          <property>aerosim/basis/de_alpha</property>
        </product>
        <product>
          <value>0.5768289988646687</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup35</property>
          <property>aerosim/basis/de_alpha</property>
        </product>
        <product>
          <value>0.3373293336745816</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub35</property>
          <property>aerosim/basis/de3</property>
        </product>
        <product>
          <value>2.014233851908224</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup36</property>
          <property>aerosim/basis/de3</property>
        </product>
        <product>
          <value>-1.0</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/basis/A2</property>
        </product>
        <product>
          <value>-0.8</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/basis/A2</property>
        </product>
        <product>
          <value>0.04996089766919587</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub36</property>
          <property>aerosim/basis/da2</property>
        </product>
        <product>
          <value>0.05001488332141869</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup37</property>
          <property>aerosim/basis/da2</property>
        </product>
      </sum>
    </function>
    <function name="aerosim/coeff/Cn">
      <description>Cn, Eq. 31</description>
      <sum>
        <product>
          <value>0.041941430992143744</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub37</property>
          <property>aerosim/basis/uv</property>
        </product>
        <product>
          <value>0.02051507636566069</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup38</property>
          <property>aerosim/basis/uv</property>
        </product>
        <product>
          <value>-0.047053868227420685</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub38</property>
          <property>aerosim/basis/vw</property>
        </product>
        <product>
          <value>-0.1842364292072274</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup39</property>
          <property>aerosim/basis/vw</property>
        </product>
        <product>
          <value>-0.004802773238595669</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/basis/up</property>
        </product>
        <product>
          <value>-0.00480277323859567</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/basis/up</property>
        </product>
        <product>
          <value>-0.03962733779367796</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/basis/ur</property>
        </product>
        <product>
          <value>-0.024441459662652786</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/basis/ur</property>
        </product>
        <product>
          <value>-0.010004791811734508</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/basis/wp</property>
        </product>
        <product>
          <value>-0.010004791811734526</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/basis/wp</property>
        </product>
        <product>
          <value>-0.004573338677144973</value>
          <property>aerosim/mach/hsub4</property>
          <property>aerosim/basis/wr</property>
        </product>
        <product>
          <value>-0.001942477508982787</value>
          <property>aerosim/mach/hsup4</property>
          <property>aerosim/basis/wr</property>
        </product>
        <product>
          <value>0.002799308389175253</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub39</property>
          <property>aerosim/controls/da-rad</property>
        </product>
        <product>
          <value>0.002800425960242325</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup40</property>
          <property>aerosim/controls/da-rad</property>
        </product>
        <product>
          <value>-0.03700810364712737</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub40</property>
          <property>aerosim/controls/dr-rad</property>
        </product>
        <product>
          <value>-0.027750256066938716</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup41</property>
          <property>aerosim/controls/dr-rad</property>
        </product>
        <product>
          <value>-3.7165824985774594e-05</value>
          <property>aerosim/mach/hsub4</property>
          <property>aerosim/mach/sub41</property>
          <property>aerosim/basis/dr_alpha</property>
        </product>
        <product>
          <value>4.598259826173719e-05</value>
          <property>aerosim/mach/hsup4</property>
          <property>aerosim/mach/sup42</property>
          <property>aerosim/basis/dr_alpha</property>
        </product>
        <product>
          <value>0.010917536247238171</value>
          <property>aerosim/mach/hsub3</property>
          <property>aerosim/mach/sub42</property>
          <property>aerosim/basis/dr_absdr</property>
        </product>
        <product>
          <value>0.05987761801689014</value>
          <property>aerosim/mach/hsup3</property>
          <property>aerosim/mach/sup43</property>
          <property>aerosim/basis/dr_absdr</property>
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
