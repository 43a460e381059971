<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:10">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="1" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="5" auto="false" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.02" comment="Initial inter-particle distance" units_comment="metres (m)">
                <pointmin x="-1" y="-4" z="-1" />
                <pointmax x="12.5" y="4" z="7" />
            </definition>
            <commands>
                <list name="Block" printcall="false">
                    <drawbox>
                        <boxfill>all</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="0.5" y="0.5" z="0.5" />
                    </drawbox>
                    <setmknextbound next="true" />
                    <move x="0" y="0.55" z="0" />
                </list>
                <list name="BlockRow5" printcall="false">
                    <runlist name="Block" times="5" />
                    <matrixreset />
                </list>
                <list name="BlockRow6" printcall="false">
                    <runlist name="Block" times="6" />
                    <matrixreset />
                </list>
                <mainlist>
                    <setshapemode>actual | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.0" y="-3.0" z="-0.1" />
                        <size x="8.0" y="6.0" z="0.1" />
                    </drawbox>
                    <drawbox>
                        <boxfill>all^top</boxfill>
                        <point x="0.0" y="-3.0" z="0.0" />
                        <size x="8.0" y="6.0" z="3.0" />
                    </drawbox>
                    <shapeout file="Domain" reset="true" />
                    <!-- Sphere as a bullet -->
                    <setmkbound mk="10" />
                    <drawsphere radius="0.2" mask="1">
                        <point x="7.5" y="0" z="0.25" />
                    </drawsphere>
                    <_shapeout file="Ball" />
                    <!-- Wall of boxes -->
                    <setmkbound mk="51" />
                    <move x="4.20" y="-1.3" z="0.05" />
                    <runlist name="BlockRow5" />
                    <move x="4.20" y="-1.55" z="0.60" />
                    <runlist name="BlockRow6" />
                    <move x="4.20" y="-1.3" z="1.15" />
                    <runlist name="BlockRow5" />
                    <move x="4.20" y="-1.55" z="1.70" />
                    <runlist name="BlockRow6" />
                    <move x="4.20" y="-1.3" z="2.25" />
                    <runlist name="BlockRow5" />
                    <_shapeout file="Boxes" />
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="10" relativeweight="30" property="steel">
                <linearvel>
                    <vel time="0" x="0" y="0" z="1" />
                    <vel time="0.50" x="0" y="0" z="1" />
                    <vel time="0.50" x="0" y="0" z="0" />
                    <vel time="0.60" x="0" y="0" z="0" />
                    <vel time="0.60" x="-5" y="0" z="0.1" />
                    <vel time="2.02" x="-5" y="0" z="0.1" />
                    <vel time="2.02" x="0" y="0" z="0" />
                    <vel time="2.20" x="0" y="0" z="0" />
                    <vel time="2.20" x="none" y="none" z="none" />
                </linearvel>
            </floating>
            <floating mkbound="51-77" relativeweight="1" property="soft-wood" />
        </floatings>
        <properties>
            <propertyfile file="Floating_Materials.xml" path="materials" />
            <links>
                <link mkbound="0" property="steel" comment="Property for the fixed bound" />
            </links>
        </properties>
    </casedef>
    <execution>
        <special>
            <chrono>
                <_savedata value="0.02" comment="Saves CSV with data exchange for each time interval (0=all steps)" />
                <schemescale value="1" comment="Scale used to create the initial scheme of Chrono objects (default=1)" />
                <collision activate="true">
                    <distancedp value="0.5" comment="Allowed collision overlap according Dp (default=0.5)" />
                    <contactmethod value="0" comment="Contact method type. 0:NSC (Non Smooth Contacts), 1:SMC (SMooth Contacts). (default=0)" />
                </collision>
                <bodyfixed id="domain" mkbound="0" modelfile="AutoActual" modelnormal="invert" />
                <bodyfloating id="ball" mkbound="10" modelfile="AutoActual" />
                <bodyfloating id="box" mkbound="51-77" modelfile="AutoActual" />
            </chrono>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.01" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="1" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="0" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="3" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="4.0" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
        <particles np="1040455" nb="1040455" nbf="934206" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="0" y="-3" z="-0.1" />
                    <posmax x="8" y="3" z="3" />
                </positions>
                <fixed count="934206" id="0-934205" mkcount="1" mkvalues="10" />
                <floating count="106249" id="934206-1040454" mkcount="28" mkvalues="20,61-87" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="934206" property="steel" />
            <floating mkbound="10" mk="20" begin="934206" count="4945" property="steel">
                <massbody value="1186.8" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="7.5" y="-1.91286e-17" z="0.26" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="21.2049" v12="5.82034e-16" v13="1.2948e-16" />
                    <values v21="5.82034e-16" v22="21.2049" v23="6.14092e-18" />
                    <values v31="1.2948e-16" v32="6.14092e-18" v33="21.2049" />
                </inertia>
                <linearvel units_comment="m/s">
                    <vel time="0" x="0" y="0" z="1" />
                    <vel time="0.5" x="0" y="0" z="1" />
                    <vel time="0.5" x="0" y="0" z="0" />
                    <vel time="0.6" x="0" y="0" z="0" />
                    <vel time="0.6" x="-5" y="0" z="0.1" />
                    <vel time="2.02" x="-5" y="0" z="0.1" />
                    <vel time="2.02" x="0" y="0" z="0" />
                    <vel time="2.2" x="0" y="0" z="0" />
                    <vel time="2.2" x="none" y="none" z="none" />
                </linearvel>
            </floating>
            <floating mkbound="51" mk="61" begin="939151" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="-1.05" z="0.31" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="5.76428e-16" v13="5.55112e-20" />
                    <values v21="5.76428e-16" v22="2.088" v23="-4.44089e-19" />
                    <values v31="5.55112e-20" v32="-4.44089e-19" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="52" mk="62" begin="942903" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="-0.49" z="0.31" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="5.18474e-16" v13="5.55112e-20" />
                    <values v21="5.18474e-16" v22="2.088" v23="5.55112e-19" />
                    <values v31="5.55112e-20" v32="5.55112e-19" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="53" mk="63" begin="946655" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="0.05" z="0.31" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="3.75311e-16" v13="5.55112e-20" />
                    <values v21="3.75311e-16" v22="2.088" v23="3.66374e-18" />
                    <values v31="5.55112e-20" v32="3.66374e-18" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="54" mk="64" begin="950407" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="0.59" z="0.31" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="2.0961e-16" v13="5.55112e-20" />
                    <values v21="2.0961e-16" v22="2.088" v23="-4.21885e-18" />
                    <values v31="5.55112e-20" v32="-4.21885e-18" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="55" mk="65" begin="954159" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="1.15" z="0.31" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="2.70006e-16" v13="5.55112e-20" />
                    <values v21="2.70006e-16" v22="2.088" v23="2.63123e-17" />
                    <values v31="5.55112e-20" v32="2.63123e-17" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="56" mk="66" begin="957911" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="-1.29" z="0.85" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="-3.51719e-16" v13="-5.93969e-18" />
                    <values v21="-3.51719e-16" v22="2.088" v23="-4.44089e-19" />
                    <values v31="-5.93969e-18" v32="-4.44089e-19" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="57" mk="67" begin="961663" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="-0.75" z="0.85" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="-3.57048e-16" v13="-5.93969e-18" />
                    <values v21="-3.57048e-16" v22="2.088" v23="-4.44089e-19" />
                    <values v31="-5.93969e-18" v32="-4.44089e-19" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="58" mk="68" begin="965415" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="-0.19" z="0.85" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="5.87086e-16" v13="-5.93969e-18" />
                    <values v21="5.87086e-16" v22="2.088" v23="4.21885e-18" />
                    <values v31="-5.93969e-18" v32="4.21885e-18" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="59" mk="69" begin="969167" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="0.35" z="0.85" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="-1.66644e-16" v13="-5.93969e-18" />
                    <values v21="-1.66644e-16" v22="2.088" v23="-1.94289e-17" />
                    <values v31="-5.93969e-18" v32="-1.94289e-17" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="60" mk="70" begin="972919" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="0.91" z="0.85" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="1.22125e-16" v13="-5.93969e-18" />
                    <values v21="1.22125e-16" v22="2.088" v23="-1.9984e-18" />
                    <values v31="-5.93969e-18" v32="-1.9984e-18" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="61" mk="71" begin="976671" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="1.45" z="0.85" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="2.87326e-16" v13="-5.93969e-18" />
                    <values v21="2.87326e-16" v22="2.088" v23="5.55112e-19" />
                    <values v31="-5.93969e-18" v32="5.55112e-19" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="62" mk="72" begin="980423" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="-1.05" z="1.41" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="5.76428e-16" v13="-1.4988e-18" />
                    <values v21="5.76428e-16" v22="2.088" v23="1.55431e-18" />
                    <values v31="-1.4988e-18" v32="1.55431e-18" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="63" mk="73" begin="984175" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="-0.49" z="1.41" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="5.18474e-16" v13="-1.4988e-18" />
                    <values v21="5.18474e-16" v22="2.088" v23="2.60902e-17" />
                    <values v31="-1.4988e-18" v32="2.60902e-17" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="64" mk="74" begin="987927" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="0.05" z="1.41" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="3.75311e-16" v13="-1.4988e-18" />
                    <values v21="3.75311e-16" v22="2.088" v23="1.88738e-18" />
                    <values v31="-1.4988e-18" v32="1.88738e-18" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="65" mk="75" begin="991679" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="0.59" z="1.41" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="2.0961e-16" v13="-1.4988e-18" />
                    <values v21="2.0961e-16" v22="2.088" v23="5.77316e-18" />
                    <values v31="-1.4988e-18" v32="5.77316e-18" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="66" mk="76" begin="995431" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="1.15" z="1.41" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="2.70006e-16" v13="-1.4988e-18" />
                    <values v21="2.70006e-16" v22="2.088" v23="-1.11022e-19" />
                    <values v31="-1.4988e-18" v32="-1.11022e-19" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="67" mk="77" begin="999183" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="-1.29" z="1.95" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="-3.51719e-16" v13="-3.27516e-18" />
                    <values v21="-3.51719e-16" v22="2.088" v23="7.54952e-18" />
                    <values v31="-3.27516e-18" v32="7.54952e-18" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="68" mk="78" begin="1002935" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="-0.75" z="1.95" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="-3.57048e-16" v13="-3.27516e-18" />
                    <values v21="-3.57048e-16" v22="2.088" v23="4.44089e-19" />
                    <values v31="-3.27516e-18" v32="4.44089e-19" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="69" mk="79" begin="1006687" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="-0.19" z="1.95" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="5.87086e-16" v13="-3.27516e-18" />
                    <values v21="5.87086e-16" v22="2.088" v23="5.9952e-18" />
                    <values v31="-3.27516e-18" v32="5.9952e-18" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="70" mk="80" begin="1010439" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="0.35" z="1.95" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="-1.66644e-16" v13="-3.27516e-18" />
                    <values v21="-1.66644e-16" v22="2.088" v23="2.67564e-17" />
                    <values v31="-3.27516e-18" v32="2.67564e-17" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="71" mk="81" begin="1014191" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="0.91" z="1.95" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="1.22125e-16" v13="-3.27516e-18" />
                    <values v21="1.22125e-16" v22="2.088" v23="-1.9984e-18" />
                    <values v31="-3.27516e-18" v32="-1.9984e-18" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="72" mk="82" begin="1017943" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="1.45" z="1.95" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="2.87326e-16" v13="-3.27516e-18" />
                    <values v21="2.87326e-16" v22="2.088" v23="1.11022e-19" />
                    <values v31="-3.27516e-18" v32="1.11022e-19" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="73" mk="83" begin="1021695" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="-1.05" z="2.51" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="5.76428e-16" v13="-5.05151e-18" />
                    <values v21="5.76428e-16" v22="2.088" v23="-1.4988e-18" />
                    <values v31="-5.05151e-18" v32="-1.4988e-18" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="74" mk="84" begin="1025447" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="-0.49" z="2.51" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="5.18474e-16" v13="-5.05151e-18" />
                    <values v21="5.18474e-16" v22="2.088" v23="2.25375e-17" />
                    <values v31="-5.05151e-18" v32="2.25375e-17" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="75" mk="85" begin="1029199" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="0.05" z="2.51" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="3.75311e-16" v13="-5.05151e-18" />
                    <values v21="3.75311e-16" v22="2.088" v23="2.09277e-17" />
                    <values v31="-5.05151e-18" v32="2.09277e-17" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="76" mk="86" begin="1032951" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="0.59" z="2.51" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="2.0961e-16" v13="-5.05151e-18" />
                    <values v21="2.0961e-16" v22="2.088" v23="-5.32907e-18" />
                    <values v31="-5.05151e-18" v32="-5.32907e-18" v33="2.088" />
                </inertia>
            </floating>
            <floating mkbound="77" mk="87" begin="1036703" count="3752" property="soft-wood">
                <massbody value="30.016" units_comment="kg" />
                <masspart value="0.008" units_comment="kg" />
                <center x="4.45" y="1.15" z="2.51" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.088" v12="2.70006e-16" v13="-5.05151e-18" />
                    <values v21="2.70006e-16" v22="2.088" v23="3.44169e-18" />
                    <values v31="-5.05151e-18" v32="3.44169e-18" v33="2.088" />
                </inertia>
            </floating>
            <properties>
                <links>
                    <link mk="10,20" property="steel" />
                    <link mk="61-87" property="soft-wood" />
                </links>
                <property name="soft-wood">
                    <Young_Modulus value="70000000.0" comment="Young Modulus (N/m2)" />
                    <PoissonRatio value="0.10" comment="Poisson Ratio (-)" />
                    <Restitution_Coefficient value="0.50" comment="Restitution Coefficient (-)" />
                    <Kfric value="0.75" comment="Kinetic friction coefficient" />
                </property>
                <property name="steel">
                    <Young_Modulus value="210000000000.0" comment="Young Modulus (N/m2)" />
                    <PoissonRatio value="0.30" comment="Poisson Ratio (-)" />
                    <Restitution_Coefficient value="0.80" comment="Restitution Coefficient (-)" />
                    <Kfric value="0.45" comment="Kinetic friction coefficient" />
                </property>
            </properties>
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.02" units_comment="metres (m)" />
            <h value="0.034641016151" units_comment="metres (m)" />
            <b value="1428571.4286" units_comment="Pascal (Pa)" />
            <massbound value="0.008" units_comment="kg" />
            <massfluid value="0.008" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CaseBreakingWall_Domain_Actual.vtk" mk="10" mkbound="0" />
            <vtkfile name="CaseBreakingWall__Actual.vtk" mk="20,61-87" mkbound="10,51-77" />
        </vtkout>
    </execution>
</case>
