<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:15">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="2" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)" />
            <hswl value="1" auto="false" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <!-- <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" /> -->
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.0" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.01" units_comment="metres (m)">
                <pointmin x="-0.05" y="-0.05" z="-0.05" />
                <pointmax x="2" y="1" z="1" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="0.4" y="0.67" z="0.3" />
                    </drawbox>
                    <setdrawmode mode="face" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right | front | back</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="1.6" y="0.67" z="0.4" />
                    </drawbox>
                    <shapeout file="tank" />
                    <setdrawmode mode="full" />
                    <move x="0" y="0" z="0.0085" />
                    <setmkbound mk="51" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.6" y="0.05" z="0.0" />
                        <size x="0.05" y="0.1" z="0.05" />
                    </drawbox>
                    <setmkbound mk="52" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.6" y="0.2" z="0.0" />
                        <size x="0.05" y="0.1" z="0.05" />
                    </drawbox>
                    <setmkbound mk="53" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.6" y="0.35" z="0.0" />
                        <size x="0.05" y="0.1" z="0.05" />
                    </drawbox>
                    <setmkbound mk="54" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.6" y="0.5" z="0.0" />
                        <size x="0.05" y="0.1" z="0.05" />
                    </drawbox>
                    <setmkbound mk="55" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.6" y="0.12" z="0.06" />
                        <size x="0.05" y="0.1" z="0.05" />
                    </drawbox>
                    <setmkbound mk="56" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.6" y="0.27" z="0.06" />
                        <size x="0.05" y="0.1" z="0.05" />
                    </drawbox>
                    <setmkbound mk="57" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.6" y="0.42" z="0.06" />
                        <size x="0.05" y="0.1" z="0.05" />
                    </drawbox>
                    <setmkbound mk="58" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.6" y="0.19" z="0.12" />
                        <size x="0.05" y="0.1" z="0.05" />
                    </drawbox>
                    <setmkbound mk="59" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.6" y="0.32" z="0.12" />
                        <size x="0.05" y="0.1" z="0.05" />
                    </drawbox>
                    <setmkbound mk="60" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="1.3" y="0.05" z="0.0" />
                        <size x="0.05" y="0.1" z="0.05" />
                    </drawbox>
                    <setmkbound mk="61" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="1.3" y="0.2" z="0.0" />
                        <size x="0.05" y="0.1" z="0.05" />
                    </drawbox>
                    <setmkbound mk="62" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="1.3" y="0.35" z="0.0" />
                        <size x="0.05" y="0.1" z="0.05" />
                    </drawbox>
                    <setmkbound mk="63" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="1.3" y="0.5" z="0.0" />
                        <size x="0.05" y="0.1" z="0.05" />
                    </drawbox>
                    <setmkbound mk="64" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="1.3" y="0.12" z="0.06" />
                        <size x="0.05" y="0.1" z="0.05" />
                    </drawbox>
                    <setmkbound mk="65" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="1.3" y="0.27" z="0.06" />
                        <size x="0.05" y="0.1" z="0.05" />
                    </drawbox>
                    <setmkbound mk="66" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="1.3" y="0.42" z="0.06" />
                        <size x="0.05" y="0.1" z="0.05" />
                    </drawbox>
                    <setmkbound mk="67" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="1.3" y="0.19" z="0.12" />
                        <size x="0.05" y="0.1" z="0.05" />
                    </drawbox>
                    <setmkbound mk="68" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="1.3" y="0.32" z="0.12" />
                        <size x="0.05" y="0.1" z="0.05" />
                    </drawbox>
                    <shapeout file="" reset="true" />
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="51-68" relativeweight="1.25" property="hard-wood">
                <masspart value="distributed_bodymass" />
            </floating>
        </floatings>
        <properties>
            <propertyfile file="Floating_Materials.xml" path="materials" />
            <property name="userdef01" Restitution_Coefficient_User="0.65" comment="User redefinition for Restitution Coefficient (-)" />
            <links>
                <link mkbound="0" property="steel + userdef01" comment="Property for the tank" />
            </links>
        </properties>
    </casedef>
    <execution>
        <special>
            <chrono>
                <_savedata value="0.01" comment="Saves CSV with data exchange for each time interval (0=all steps)" />
                <schemescale value="1" comment="Scale used to create the initial scheme of Chrono objects (default=1)" />
                <collision activate="true">
                    <distancedp value="0.5" comment="Allowed collision overlap according Dp (default=0.5)" />
                    <contactmethod value="0" comment="Contact method type. 0:NSC (Non Smooth Contacts), 1:SMC (SMooth Contacts). (default=0)" />
                </collision>
                <bodyfloating id="block" mkbound="51-68" modelfile="AutoActual" />
                <bodyfixed id="tank" mkbound="0" modelfile="AutoActual" modelnormal="invert" />
            </chrono>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (def=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Eulerian equations (def=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (def=1)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity Formulation 1:Artificial, 2:Laminar+SPS (def=1)" />
            <parameter key="Visco" value="0.05" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="1" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="2" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="3" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.01" comment="Time to freeze the floatings at simulation start (warmup) (def=0)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="1.5" comment="Time of simulation" />
            <parameter key="TimeOut" value="0.01" comment="Time between output files" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default + 0.02" y="default" z="default + 20%" />
            </simulationdomain>
        </parameters>
        <particles np="115436" nb="36236" nbf="29108" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="0" y="0" z="0" />
                    <posmax x="1.6" y="0.67" z="0.4" />
                </positions>
                <fixed count="29108" id="0-29107" mkcount="1" mkvalues="10" />
                <floating count="7128" id="29108-36235" mkcount="18" mkvalues="61-78" />
                <fluid count="79200" id="36236-115435" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="29108" property="steel+userdef01" />
            <floating mkbound="51" mk="61" begin="29108" count="396" property="hard-wood">
                <massbody value="0.495" units_comment="kg" />
                <masspart value="0.00125" units_comment="kg" />
                <center x="0.625" y="0.1" z="0.035" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.000639375" v12="-2.71051e-20" v13="1.49078e-21" />
                    <values v21="-2.71051e-20" v22="0.00028875" v23="-3.25261e-21" />
                    <values v31="1.49078e-21" v32="-3.25261e-21" v33="0.000639375" />
                </inertia>
            </floating>
            <floating mkbound="52" mk="62" begin="29504" count="396" property="hard-wood">
                <massbody value="0.495" units_comment="kg" />
                <masspart value="0.00125" units_comment="kg" />
                <center x="0.625" y="0.25" z="0.035" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.000639375" v12="-2.71051e-20" v13="1.49078e-21" />
                    <values v21="-2.71051e-20" v22="0.00028875" v23="5.42101e-22" />
                    <values v31="1.49078e-21" v32="5.42101e-22" v33="0.000639375" />
                </inertia>
            </floating>
            <floating mkbound="53" mk="63" begin="29900" count="396" property="hard-wood">
                <massbody value="0.495" units_comment="kg" />
                <masspart value="0.00125" units_comment="kg" />
                <center x="0.625" y="0.4" z="0.035" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.000639375" v12="-5.42101e-22" v13="1.49078e-21" />
                    <values v21="-5.42101e-22" v22="0.00028875" v23="3.25261e-21" />
                    <values v31="1.49078e-21" v32="3.25261e-21" v33="0.000639375" />
                </inertia>
            </floating>
            <floating mkbound="54" mk="64" begin="30296" count="396" property="hard-wood">
                <massbody value="0.495" units_comment="kg" />
                <masspart value="0.00125" units_comment="kg" />
                <center x="0.625" y="0.55" z="0.035" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.000639375" v12="-5.25838e-20" v13="1.49078e-21" />
                    <values v21="-5.25838e-20" v22="0.00028875" v23="-2.71051e-22" />
                    <values v31="1.49078e-21" v32="-2.71051e-22" v33="0.000639375" />
                </inertia>
            </floating>
            <floating mkbound="55" mk="65" begin="30692" count="396" property="hard-wood">
                <massbody value="0.495" units_comment="kg" />
                <masspart value="0.00125" units_comment="kg" />
                <center x="0.625" y="0.17" z="0.095" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.000639375" v12="-3.68629e-20" v13="-1.0842e-21" />
                    <values v21="-3.68629e-20" v22="0.00028875" v23="-5.42101e-22" />
                    <values v31="-1.0842e-21" v32="-5.42101e-22" v33="0.000639375" />
                </inertia>
            </floating>
            <floating mkbound="56" mk="66" begin="31088" count="396" property="hard-wood">
                <massbody value="0.495" units_comment="kg" />
                <masspart value="0.00125" units_comment="kg" />
                <center x="0.625" y="0.32" z="0.095" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.000639375" v12="-4.33681e-21" v13="-1.0842e-21" />
                    <values v21="-4.33681e-21" v22="0.00028875" v23="6.50521e-21" />
                    <values v31="-1.0842e-21" v32="6.50521e-21" v33="0.000639375" />
                </inertia>
            </floating>
            <floating mkbound="57" mk="67" begin="31484" count="396" property="hard-wood">
                <massbody value="0.495" units_comment="kg" />
                <masspart value="0.00125" units_comment="kg" />
                <center x="0.625" y="0.47" z="0.095" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.000639375" v12="8.13152e-21" v13="-1.0842e-21" />
                    <values v21="8.13152e-21" v22="0.00028875" v23="-6.23416e-21" />
                    <values v31="-1.0842e-21" v32="-6.23416e-21" v33="0.000639375" />
                </inertia>
            </floating>
            <floating mkbound="58" mk="68" begin="31880" count="396" property="hard-wood">
                <massbody value="0.495" units_comment="kg" />
                <masspart value="0.00125" units_comment="kg" />
                <center x="0.625" y="0.24" z="0.155" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.000639375" v12="4.98733e-20" v13="1.35525e-22" />
                    <values v21="4.98733e-20" v22="0.00028875" v23="-2.71051e-22" />
                    <values v31="1.35525e-22" v32="-2.71051e-22" v33="0.000639375" />
                </inertia>
            </floating>
            <floating mkbound="59" mk="69" begin="32276" count="396" property="hard-wood">
                <massbody value="0.495" units_comment="kg" />
                <masspart value="0.00125" units_comment="kg" />
                <center x="0.625" y="0.37" z="0.155" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.000639375" v12="2.38524e-20" v13="1.35525e-22" />
                    <values v21="2.38524e-20" v22="0.00028875" v23="-2.71051e-22" />
                    <values v31="1.35525e-22" v32="-2.71051e-22" v33="0.000639375" />
                </inertia>
            </floating>
            <floating mkbound="60" mk="70" begin="32672" count="396" property="hard-wood">
                <massbody value="0.495" units_comment="kg" />
                <masspart value="0.00125" units_comment="kg" />
                <center x="1.325" y="0.1" z="0.035" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.000639375" v12="-2.98156e-20" v13="2.98156e-21" />
                    <values v21="-2.98156e-20" v22="0.00028875" v23="-3.25261e-21" />
                    <values v31="2.98156e-21" v32="-3.25261e-21" v33="0.000639375" />
                </inertia>
            </floating>
            <floating mkbound="61" mk="71" begin="33068" count="396" property="hard-wood">
                <massbody value="0.495" units_comment="kg" />
                <masspart value="0.00125" units_comment="kg" />
                <center x="1.325" y="0.25" z="0.035" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.000639375" v12="-3.84892e-20" v13="2.98156e-21" />
                    <values v21="-3.84892e-20" v22="0.00028875" v23="5.42101e-22" />
                    <values v31="2.98156e-21" v32="5.42101e-22" v33="0.000639375" />
                </inertia>
            </floating>
            <floating mkbound="62" mk="72" begin="33464" count="396" property="hard-wood">
                <massbody value="0.495" units_comment="kg" />
                <masspart value="0.00125" units_comment="kg" />
                <center x="1.325" y="0.4" z="0.035" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.000639375" v12="-3.25261e-20" v13="2.98156e-21" />
                    <values v21="-3.25261e-20" v22="0.00028875" v23="3.25261e-21" />
                    <values v31="2.98156e-21" v32="3.25261e-21" v33="0.000639375" />
                </inertia>
            </floating>
            <floating mkbound="63" mk="73" begin="33860" count="396" property="hard-wood">
                <massbody value="0.495" units_comment="kg" />
                <masspart value="0.00125" units_comment="kg" />
                <center x="1.325" y="0.55" z="0.035" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.000639375" v12="6.50521e-21" v13="2.98156e-21" />
                    <values v21="6.50521e-21" v22="0.00028875" v23="-2.71051e-22" />
                    <values v31="2.98156e-21" v32="-2.71051e-22" v33="0.000639375" />
                </inertia>
            </floating>
            <floating mkbound="64" mk="74" begin="34256" count="396" property="hard-wood">
                <massbody value="0.495" units_comment="kg" />
                <masspart value="0.00125" units_comment="kg" />
                <center x="1.325" y="0.17" z="0.095" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.000639375" v12="1.19262e-20" v13="-4.47233e-21" />
                    <values v21="1.19262e-20" v22="0.00028875" v23="-5.42101e-22" />
                    <values v31="-4.47233e-21" v32="-5.42101e-22" v33="0.000639375" />
                </inertia>
            </floating>
            <floating mkbound="65" mk="75" begin="34652" count="396" property="hard-wood">
                <massbody value="0.495" units_comment="kg" />
                <masspart value="0.00125" units_comment="kg" />
                <center x="1.325" y="0.32" z="0.095" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.000639375" v12="2.81893e-20" v13="-4.47233e-21" />
                    <values v21="2.81893e-20" v22="0.00028875" v23="6.50521e-21" />
                    <values v31="-4.47233e-21" v32="6.50521e-21" v33="0.000639375" />
                </inertia>
            </floating>
            <floating mkbound="66" mk="76" begin="35048" count="396" property="hard-wood">
                <massbody value="0.495" units_comment="kg" />
                <masspart value="0.00125" units_comment="kg" />
                <center x="1.325" y="0.47" z="0.095" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.000639375" v12="-1.95156e-20" v13="-4.47233e-21" />
                    <values v21="-1.95156e-20" v22="0.00028875" v23="-6.23416e-21" />
                    <values v31="-4.47233e-21" v32="-6.23416e-21" v33="0.000639375" />
                </inertia>
            </floating>
            <floating mkbound="67" mk="77" begin="35444" count="396" property="hard-wood">
                <massbody value="0.495" units_comment="kg" />
                <masspart value="0.00125" units_comment="kg" />
                <center x="1.325" y="0.24" z="0.155" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.000639375" v12="7.04731e-21" v13="1.35525e-22" />
                    <values v21="7.04731e-21" v22="0.00028875" v23="-2.71051e-22" />
                    <values v31="1.35525e-22" v32="-2.71051e-22" v33="0.000639375" />
                </inertia>
            </floating>
            <floating mkbound="68" mk="78" begin="35840" count="396" property="hard-wood">
                <massbody value="0.495" units_comment="kg" />
                <masspart value="0.00125" units_comment="kg" />
                <center x="1.325" y="0.37" z="0.155" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.000639375" v12="-1.89735e-20" v13="1.35525e-22" />
                    <values v21="-1.89735e-20" v22="0.00028875" v23="-2.71051e-22" />
                    <values v31="1.35525e-22" v32="-2.71051e-22" v33="0.000639375" />
                </inertia>
            </floating>
            <fluid mkfluid="0" mk="1" begin="36236" count="79200" />
            <properties>
                <links>
                    <link mk="10" property="steel+userdef01" />
                    <link mk="61-78" property="hard-wood" />
                </links>
                <property name="steel">
                    <Young_Modulus value="210000000000.0" comment="Young Modulus (N/m2)" />
                    <PoissonRatio value="0.35" comment="Poisson Ratio (-)" />
                    <Restitution_Coefficient value="0.80" comment="Restitution Coefficient (-)" />
                    <Kfric value="0.35" comment="Kinetic friction coefficient" />
                </property>
                <property name="hard-wood">
                    <Young_Modulus value="200000000.0" comment="Young Modulus (N/m2)" />
                    <PoissonRatio value="0.20" comment="Poisson Ratio (-)" />
                    <Restitution_Coefficient value="0.60" comment="Restitution Coefficient (-)" />
                    <Kfric value="0.70" comment="Kinetic friction coefficient" />
                </property>
                <property name="userdef01" Restitution_Coefficient_User="0.65" comment="User redefinition for Restitution Coefficient (-)" />
            </properties>
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.01" units_comment="metres (m)" />
            <h value="0.017320508076" units_comment="metres (m)" />
            <b value="560571.42857" units_comment="Pascal (Pa)" />
            <massbound value="0.001" units_comment="kg" />
            <massfluid value="0.001" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CaseSolidsCHRONO_tank_Actual.vtk" mk="10" mkbound="0" />
            <vtkfile name="CaseSolidsCHRONO__Actual.vtk" mk="61-78" mkbound="51-68" />
        </vtkout>
    </execution>
</case>
