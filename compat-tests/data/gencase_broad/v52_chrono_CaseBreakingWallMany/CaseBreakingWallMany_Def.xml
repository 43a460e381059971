<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase4 v4.0.087 (26-02-2019)" date="27-02-2019 22:49:25">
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
                        <size x="0.2" y="0.2" z="0.2" />
                    </drawbox>
                    <setmknextbound next="true" />
                    <move x="0" y="0.22" z="0" />
                </list>
                <list name="BlockRow1" printcall="false">
                    <matrixsave />
                    <runlist name="Block" times="12" />
                    <matrixload />
                    <move x="0" y="0" z="0.22" />
                </list>
                <list name="BlockRow2" printcall="false">
                    <matrixsave />
                    <move x="0" y="-0.11" z="0" />
                    <runlist name="Block" times="13" />
                    <matrixload />
                    <move x="0" y="0" z="0.22" />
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
                    <runlist name="BlockRow1" />
                    <runlist name="BlockRow2" />
                    <runlist name="BlockRow1" />
                    <runlist name="BlockRow2" />
                    <runlist name="BlockRow1" />
                    <runlist name="BlockRow2" />
                    <runlist name="BlockRow1" />
                    <runlist name="BlockRow2" />
                    <runlist name="BlockRow1" />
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
            <floating mkbound="51-162" relativeweight="1" property="soft-wood" />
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
                <bodyfloating id="box" mkbound="51-162" modelfile="AutoActual" />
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
            <parameter key="PartsOutMax" value="1" comment="%/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimun and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
